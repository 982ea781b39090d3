#pragma once
// What a TBB parallel loop guarantees, told to ThreadSanitizer: everything the caller did
// before the loop happens before every body, and every body before the caller goes on. TBB
// hands its tasks over inside libtbb.so, which Debian builds without the sanitizer, so TSan
// cannot see it and would report every read of the caller's data in a body. Bodies are not
// ordered among themselves: a race between two of them is still reported. No-ops unless
// built with -fsanitize=thread (CDPR_SANITIZE=thread, scripts/reliability.sh --only tsan).

#if defined(__SANITIZE_THREAD__)
#define CDPR_TSAN 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define CDPR_TSAN 1
#endif
#endif

#ifdef CDPR_TSAN
extern "C" void __tsan_acquire(void* addr);
extern "C" void __tsan_release(void* addr);
#endif

namespace cdpr::engine {

class ThreadHandOver {
 public:
  /// In the caller, before the loop starts.
  void before_loop() { release(&start_); }
  /// At the start of each body.
  void body_begins() { acquire(&start_); }
  /// At the end of each body.
  void body_ends() { release(&end_); }
  /// In the caller, once the loop has returned.
  void after_loop() { acquire(&end_); }

 private:
#ifdef CDPR_TSAN
  static void acquire(char* at) { __tsan_acquire(at); }
  static void release(char* at) { __tsan_release(at); }
#else
  static void acquire(char*) {}
  static void release(char*) {}
#endif
  char start_ = 0, end_ = 0;
};

}  // namespace cdpr::engine
