#pragma once
// The slowest end-to-end tests run under the sanitizers too (scripts/reliability.sh), where
// the solvers run 10-30x slower (ASan checks every copy of Eigen's small temporaries, which
// -O1 leaves un-inlined). Sanitized builds define CDPR_SANITIZED on every test target, and
// those tests take a smaller resolution there: the same assertions on a coarser grid, with
// fewer index points or samples.

namespace cdpr::test {

#ifdef CDPR_SANITIZED
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif

/// `release` in an ordinary build, `sanitized` in a sanitized one.
template <typename T>
constexpr T sized(T release, T sanitized) {
  return kSanitized ? sanitized : release;
}

}  // namespace cdpr::test
