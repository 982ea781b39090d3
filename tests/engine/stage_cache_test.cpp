// The stage cache of a job: stages kept across a resume, other ranks' files read but never
// written, this rank's own stages winning, broken files refused with their path.
#include <catch2/catch.hpp>

#include <fstream>

#include "engine/build_id.hpp"
#include "engine/cluster.hpp"
#include "engine/stage_cache.hpp"
#include "tests/temp_dir.hpp"

using cdpr::engine::StageCache;
using Catch::Matchers::Contains;

namespace {

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST_CASE("Stage cache: stages of other ranks' files are found on resume, never written", "[engine][stages]") {
  const cdpr::test::TempDir dir;
  const std::string rank0 = dir.file("stages.rank0.json"), rank1 = dir.file("stages.rank1.json");
  {
    StageCache first(rank0, false);
    first.store("run_1", "k1", "[1.5]");
    first.store("shared", "k", "\"rank 0's\"");
    StageCache second(rank1, false);
    second.store("run_2", "k2", "[2.5]");
    second.store("shared", "k", "\"rank 1's\"");
  }
  const std::string rank1_before = text_of(rank1);
  StageCache resumed(rank0, true, {rank0, rank1, dir.file("stages.rank7.json")});  // rank 7's file is missing
  CHECK(resumed.find("run_1", "k1") == "[1.5]");
  CHECK(resumed.find("run_2", "k2") == "[2.5]");
  CHECK_FALSE(resumed.find("run_2", "another key"));
  CHECK(resumed.find("shared", "k") == "\"rank 0's\"");  // its own file wins
  resumed.store("run_3", "k3", "[3.5]");
  CHECK(text_of(rank1) == rank1_before);
  CHECK(StageCache(rank0, true).find("run_3", "k3") == "[3.5]");
  // Without --resume nothing is read.
  CHECK_FALSE(StageCache(rank0, false, {rank1}).find("run_2", "k2"));
}

TEST_CASE("Stage cache: a malformed file of another rank is refused with its path", "[engine][stages]") {
  const cdpr::test::TempDir dir;
  std::ofstream(dir.file("stages.rank1.json")) << "{\"run_1\": ";
  CHECK_THROWS_WITH(StageCache(dir.file("stages.rank0.json"), true, {dir.file("stages.rank1.json")}),
                    Contains("stages.rank1.json") && Contains("not valid JSON"));
  std::ofstream(dir.file("stages.rank2.json")) << "[1, 2]";
  CHECK_THROWS_WITH(StageCache(dir.file("stages.rank0.json"), true, {dir.file("stages.rank2.json")}),
                    Contains("not a JSON object"));
}

TEST_CASE("Stage cache: a flipped digit, another build or a foreign JSON file is refused", "[engine][stages]") {
  const cdpr::test::TempDir dir;
  const std::string path = dir.file("stages.json");
  StageCache(path, false).store("run_1", "k", "[1.5]");
  const std::string good = text_of(path);
  CHECK(StageCache(path, true).find("run_1", "k") == "[1.5]");
  const auto refusal = [&](const std::string& text) {
    std::ofstream(path) << text;
    try {
      StageCache cache(path, true);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  std::string flipped = good;
  flipped.replace(flipped.find("1.5"), 3, "1.7");
  CHECK_THAT(refusal(flipped), Contains("is damaged") && Contains(path));
  std::string other_build = good;
  other_build.replace(other_build.find(cdpr::engine::build_description()), 4, "xdpr");
  CHECK_THAT(refusal(other_build), Contains("another build of cdpr"));
  CHECK_THAT(refusal("{\"run_1\": {\"key\": \"k\", \"result\": [1.5]}}"), Contains("not a cdpr stage file"));
}

TEST_CASE("Cluster of one process: owns every item, gathers what it holds", "[engine][cluster]") {
  const auto one = cdpr::engine::single_process();
  CHECK(one->size() == 1);
  CHECK(one->owned(4) == std::vector<std::size_t>{0, 1, 2, 3});
  CHECK(one->all_gather({"a", "b"}, 2, "test") == std::vector<std::string>{"a", "b"});
  CHECK_THROWS_AS(one->all_gather({"a"}, 2, "test"), std::logic_error);
}
