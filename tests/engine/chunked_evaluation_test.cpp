// The engine on its own: any record, determinism across thread counts, resume after an
// interruption (also from a torn block), refused checkpoints, bad settings, memory budget.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/chunked_evaluation.hpp"
#include "engine/interruption.hpp"
#include "engine/memory_budget.hpp"
#include "tests/temp_dir.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;

namespace {

struct Record {
  double value = 0.0;
  std::int64_t index = -1;
};

// A deterministic function of the index alone, costly enough to interleave threads.
void evaluate(std::size_t begin, std::size_t end, Record* out) {
  for (std::size_t i = begin; i < end; ++i, ++out) {
    double x = static_cast<double>(i);
    for (int k = 0; k < 200; ++k) x = std::sin(x) + 0.5 * std::cos(1.3 * x + k);
    *out = {x, static_cast<std::int64_t>(i)};
  }
}

bool bitwise_equal(const std::vector<Record>& a, const std::vector<Record>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Record)) == 0;
}

constexpr std::size_t kItems = 5000;
constexpr std::uint64_t kKey = 42;

}  // namespace

TEST_CASE("Engine: every item in its own slot, bitwise identical with 1 and 2 threads", "[engine]") {
  engine::EngineOptions one, two;
  one.threads = 1;
  two.threads = 2;
  one.chunk_size = two.chunk_size = 64;
  const auto a = engine::evaluate_chunks<Record>(kItems, kKey, one, evaluate);
  const auto b = engine::evaluate_chunks<Record>(kItems, kKey, two, evaluate);
  CHECK(bitwise_equal(a, b));
  for (std::size_t i = 0; i < kItems; ++i) REQUIRE(a[i].index == static_cast<std::int64_t>(i));
}

TEST_CASE("Engine: automatic chunks are whole warm-start tiles, by the item count alone", "[engine]") {
  CHECK(engine::chunk_size_for(0) == engine::kWarmTile);
  CHECK(engine::chunk_size_for(1) == engine::kWarmTile);
  CHECK(engine::chunk_size_for(4911) == 192);  // 26 chunks: a rigid index's lattice spreads over the threads
  CHECK(engine::chunk_size_for(std::size_t{1} << 30) == engine::kLargestChunk);
  for (std::size_t items : {100, 2049, 4911, 65536, 1000001}) {
    const std::size_t chunk = engine::chunk_size_for(items);
    CHECK(chunk % engine::kWarmTile == 0);
    CHECK(((items + chunk - 1) / chunk <= engine::kChunksWanted || chunk == engine::kLargestChunk));
  }
  engine::EngineOptions given;
  given.chunk_size = 100;
  CHECK(engine::chunk_size(given, 5000) == 100);
  // An evaluation whose items depend on their place in a 64-item tile counted from the chunk's
  // start (as warm starts do) gives the same records with automatic chunks, chunks of one
  // tile and the old 4096, on 1 and 2 threads.
  const auto tiled = [](std::size_t begin, std::size_t end, Record* out) {
    evaluate(begin, end, out);
    for (std::size_t i = begin; i < end; ++i, ++out) out->value += static_cast<double>((i - begin) % engine::kWarmTile);
  };
  engine::EngineOptions automatic, one_tile, old;
  one_tile.chunk_size = engine::kWarmTile;
  old.chunk_size = 4096;
  const auto reference = engine::evaluate_chunks<Record>(kItems, kKey, one_tile, tiled);
  for (int threads : {1, 2}) {
    automatic.threads = old.threads = threads;
    CHECK(bitwise_equal(engine::evaluate_chunks<Record>(kItems, kKey, automatic, tiled), reference));
    CHECK(bitwise_equal(engine::evaluate_chunks<Record>(kItems, kKey, old, tiled), reference));
  }
  engine::EngineOptions odd;
  odd.chunk_size = 100;  // no whole tiles: other records, so the check above can fail
  CHECK_FALSE(bitwise_equal(engine::evaluate_chunks<Record>(kItems, kKey, odd, tiled), reference));
}

TEST_CASE("Engine: an interrupted run resumes without losing work and ends identical", "[engine]") {
  const test::TempDir dir;
  const std::string path = dir.file("run.bin");
  engine::EngineOptions plain;
  plain.chunk_size = 100;
  const auto reference = engine::evaluate_chunks<Record>(kItems, kKey, plain, evaluate);

  engine::EngineOptions interrupted = plain;
  interrupted.checkpoint = path;
  interrupted.interrupt_after_chunks = 5;
  interrupted.threads = 2;
  CHECK_THROWS_AS(engine::evaluate_chunks<Record>(kItems, kKey, interrupted, evaluate), engine::Interrupted);
  CHECK_FALSE(engine::interrupt_requested());
  const auto size_after_stop = std::filesystem::file_size(path);
  CHECK(size_after_stop > 5 * 100 * sizeof(Record));

  // A kill in the middle of a write leaves a torn block: cut the last block short; it must
  // be dropped (and evaluated again), the blocks before it kept.
  std::filesystem::resize_file(path, size_after_stop - 50);

  engine::EngineOptions resumed = plain;
  resumed.checkpoint = path;
  resumed.resume = true;
  resumed.threads = 1;
  engine::EngineReport report;
  resumed.report = &report;
  const auto finished = engine::evaluate_chunks<Record>(kItems, kKey, resumed, evaluate);
  CHECK(bitwise_equal(finished, reference));
  // The finished chunks were read back, not recomputed; the torn one was recomputed.
  CHECK(report.resumed >= 4 * 100);
  CHECK(report.resumed % 100 == 0);
  CHECK(report.resumed + report.evaluated == kItems);
  CHECK(report.evaluated > 0);

  // A checkpoint of other inputs (key), of another size or record type is refused, not mixed in.
  CHECK_THROWS_WITH(engine::evaluate_chunks<Record>(kItems, kKey + 1, resumed, evaluate),
                    Contains("belongs to a different study"));
  CHECK_THROWS_WITH(engine::evaluate_chunks<Record>(kItems + 1, kKey, resumed, evaluate),
                    Contains("belongs to a different study"));
  auto as_doubles = [](std::size_t b, std::size_t e, double* out) {
    for (std::size_t i = b; i < e; ++i) *out++ = static_cast<double>(i);
  };
  CHECK_THROWS_WITH(engine::evaluate_chunks<double>(kItems, kKey, resumed, as_doubles),
                    Contains("holds records of 16 bytes, this study writes 8"));
}

// Under ThreadSanitizer this is also the regression of the hand-over's exception path: a body
// that throws ends the loop and TBB rethrows in the caller, past the code after the loop, so the
// bodies' end must still be told to TSan (engine/thread_hand_over.hpp), or the caller's next
// use of what the bodies wrote is reported as a race.
TEST_CASE("Engine: an evaluation that throws reaches the caller and the next run is whole", "[engine]") {
  engine::EngineOptions two;
  two.threads = 2;
  two.chunk_size = 16;
  std::vector<int> touched(kItems, 0);
  const auto failing = [&](std::size_t begin, std::size_t end, Record* out) {
    for (std::size_t i = begin; i < end; ++i) touched[i] = 1;
    if (begin >= kItems / 2) throw std::runtime_error("solver exploded at item " + std::to_string(begin));
    evaluate(begin, end, out);
  };
  CHECK_THROWS_WITH(engine::evaluate_chunks<Record>(kItems, kKey, two, failing), Contains("solver exploded at item"));
  CHECK(std::count(touched.begin(), touched.end(), 1) >= 16);  // the caller reads what the bodies wrote
  const auto again = engine::evaluate_chunks<Record>(kItems, kKey, two, evaluate);
  CHECK(again.back().index == static_cast<std::int64_t>(kItems - 1));
}

TEST_CASE("Engine: bad settings and oversized sets are refused with the value and the limit", "[engine]") {
  engine::EngineOptions bad;
  bad.threads = -1;
  CHECK_THROWS_WITH(engine::evaluate_chunks<Record>(10, kKey, bad, evaluate), Contains("--threads = -1"));
  bad.threads = engine::kMaxThreads + 1;
  CHECK_THROWS_WITH(engine::validate(bad), Contains("must be between 1 and 4096"));

  CHECK_NOTHROW(engine::require_memory("a grid", 1000, 100, 1e6));
  CHECK_THROWS_WITH(engine::require_memory("plane grid 100000000 x 100000000", 1e16, 152, engine::kDefaultMemoryBudget),
                    Contains("plane grid 100000000 x 100000000 has 1e+16 points") && Contains("budget of 4 GiB"));
  CHECK_THROWS_WITH(engine::require_memory("a grid", INFINITY, 1, 1e9), Contains("a grid has inf points"));
}

// Hidden: run only by scripts/reliability.sh under ThreadSanitizer, which must report it. Every
// chunk adds to one plain counter with no lock: a real race between two bodies, which the
// engine's hand-over annotations (engine/thread_hand_over.hpp) and tests/tsan.supp must leave
// visible. Were it silent, the suites' clean runs would prove nothing.
TEST_CASE("Engine: a race between two chunks is reported by ThreadSanitizer", "[.][tsan_canary]") {
  engine::EngineOptions two;
  two.threads = 2;
  two.chunk_size = 8;
  double shared_sum = 0.0;
  engine::evaluate_chunks<Record>(kItems, kKey, two, [&](std::size_t begin, std::size_t end, Record* out) {
    evaluate(begin, end, out);
    shared_sum += out->value;
  });
  CHECK(std::isfinite(shared_sum));
}
