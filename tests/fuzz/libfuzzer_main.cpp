// One libFuzzer target: CDPR_FUZZ_TARGET names a function of tests/fuzz/fuzz_targets.hpp.
#include "tests/fuzz/fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  cdpr::fuzz::CDPR_FUZZ_TARGET(data, size);
  return 0;
}
