#pragma once
// What a TBB parallel loop guarantees, told to ThreadSanitizer: everything the caller did
// before the loop happens before every body, and every body before the caller goes on. TBB
// hands its tasks over inside libtbb.so, which Debian builds without the sanitizer, so TSan
// cannot see it and would report every read of the caller's data in a body. Bodies are not
// ordered among themselves: a race between two of them is still reported. No-ops unless
// built with -fsanitize=thread (CDPR_SANITIZE=thread, scripts/reliability.sh --only tsan).

#include <tbb/parallel_for.h>

#include <utility>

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

namespace hand_over {

/// The start of every loop: a static address, so that a body acquires before it reads anything
/// of the caller's, even the loop's captures (which TBB may hold by reference, on its stack).
inline char loop_start = 0;

#ifdef CDPR_TSAN
inline void acquire(char* at) { __tsan_acquire(at); }
inline void release(char* at) { __tsan_release(at); }
#else
inline void acquire(char*) {}
inline void release(char*) {}
#endif

/// Calls Mark(at) when it goes out of scope, an exception's way out included: a body that
/// throws ends the loop, and TBB rethrows in the caller, past the code written after the loop.
template <void (*Mark)(char*)>
class OnExit {
 public:
  explicit OnExit(char* at) : at_(at) {}
  ~OnExit() { Mark(at_); }
  OnExit(const OnExit&) = delete;
  OnExit& operator=(const OnExit&) = delete;

 private:
  char* at_;
};

}  // namespace hand_over

/// tbb::parallel_for(range, body, partitioner...) with its hand-over told to TSan.
template <typename Range, typename Body, typename... Partitioner>
void parallel_for_handed_over(const Range& range, const Body& body, Partitioner&&... partitioner) {
  char end = 0;
  const hand_over::OnExit<hand_over::acquire> joined(&end);  // also when TBB rethrows here
  const auto each = [&](const Range& part) {
    hand_over::acquire(&hand_over::loop_start);
    const hand_over::OnExit<hand_over::release> ended(&end);  // also when body(part) throws
    body(part);
  };
  hand_over::release(&hand_over::loop_start);  // after `each` is built: TBB reads it in the workers
  tbb::parallel_for(range, each, std::forward<Partitioner>(partitioner)...);
}

}  // namespace cdpr::engine
