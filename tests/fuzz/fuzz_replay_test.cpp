// Every fuzz target over its seed corpus and over every input a fuzzer ever crashed it with
// (tests/fuzz/regressions/<target>/): a crash once found stays a test.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "tests/fuzz/fuzz_targets.hpp"

namespace {

const std::filesystem::path kFuzzDir = std::filesystem::path(CDPR_SOURCE_DIR) / "tests" / "fuzz";

int replay(const cdpr::fuzz::Target& target, const std::filesystem::path& folder) {
  int inputs = 0;
  if (!std::filesystem::is_directory(folder)) return 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (!entry.is_regular_file()) continue;  // plans/robots/, the robot files the plans name
    std::ifstream in(entry.path(), std::ios::binary);
    const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    INFO(target.name << ": " << entry.path().string());
    target.run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    ++inputs;
  }
  return inputs;
}

}  // namespace

TEST_CASE("Fuzz targets: the seed corpus and every past crash end in a result or a clear error", "[fuzz]") {
  for (const cdpr::fuzz::Target& target : cdpr::fuzz::targets()) {
    const int seeds = replay(target, kFuzzDir / "corpus" / target.name);
    replay(target, kFuzzDir / "regressions" / target.name);
    INFO(target.name);
    CHECK(seeds > 0);
  }
  // The example plans are part of the plan corpus.
  CHECK(replay(cdpr::fuzz::targets()[1], std::filesystem::path(CDPR_SOURCE_DIR) / "plans") >= 8);
}
