#pragma once
// The fuzzed entry points of cdpr's inputs: robot files, CASPR models, plan files, engine checkpoints,
// stage files and the number parsers of the command line. Each takes arbitrary bytes; a
// malformed input must end in std::invalid_argument with a message (caught here), anything
// else (another exception, a crash, a sanitizer report, a hang) is a bug. Run by libFuzzer
// (tests/fuzz/libfuzzer_main.cpp) and replayed over the corpus and every past crash by the
// test suite (tests/fuzz/fuzz_replay_test.cpp).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace cdpr::fuzz {

void robot_file(const std::uint8_t* data, std::size_t size);
void plan_file(const std::uint8_t* data, std::size_t size);
void checkpoint_file(const std::uint8_t* data, std::size_t size);
void stage_file(const std::uint8_t* data, std::size_t size);
void numbers(const std::uint8_t* data, std::size_t size);
void caspr_file(const std::uint8_t* data, std::size_t size);

struct Target {
  const char* name;
  void (*run)(const std::uint8_t*, std::size_t);
};
/// Every target, by the name of its corpus folder.
const std::vector<Target>& targets();

}  // namespace cdpr::fuzz
