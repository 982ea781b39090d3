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

/// The start of every loop: a static address, so that a body acquires before it reads anything
/// of the caller's, even the loop's captures (which TBB may hold by reference, on its stack).
inline char loop_start = 0;

class ThreadHandOver {
 public:
  /// In the caller, before the loop starts.
  static void before_loop() { release(&loop_start); }
  /// At the start of each body, before it reads any capture.
  static void body_begins() { acquire(&loop_start); }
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
  char end_ = 0;
};

}  // namespace cdpr::engine
