// Checkpoints that cannot lie: each part of a checkpoint file corrupted in turn is refused
// with a message naming the file and the part; only a tail cut short by a kill is dropped.
#include <catch2/catch.hpp>

#include <cstddef>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "engine/build_id.hpp"
#include "engine/checkpoint.hpp"
#include "engine/hash.hpp"
#include "tests/temp_dir.hpp"

using cdpr::engine::Checkpoint;
using cdpr::engine::CheckpointShape;
using Catch::Matchers::Contains;

namespace {

constexpr CheckpointShape kShape{0x1234, 1000, 100, sizeof(double)};
constexpr std::size_t kHeader = 56, kBlock = 16 + 100 * sizeof(double) + 8;

std::vector<char> bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::string& path, const std::vector<char>& bytes) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// A checkpoint with chunks 0-4 finished.
std::vector<char> good_checkpoint(const std::string& path) {
  {
    Checkpoint c(path, kShape, false);
    std::vector<double> records(100);
    for (std::size_t chunk = 0; chunk < 5; ++chunk) {
      for (std::size_t i = 0; i < records.size(); ++i) records[i] = static_cast<double>(chunk * 100 + i) * 0.5;
      c.append(chunk, records.data(), records.size());
    }
  }
  return bytes_of(path);
}

template <typename T>
void put(std::vector<char>* bytes, std::size_t offset, T value) {
  std::memcpy(bytes->data() + offset, &value, sizeof value);
}

// The header's checksum recomputed, as a writer of these values would have.
void reseal(std::vector<char>* bytes) {
  put<std::uint64_t>(bytes, 48, cdpr::engine::fnv1a(bytes->data(), 48));
}

std::string refusal(const std::string& path, const std::vector<char>& bytes) {
  write_bytes(path, bytes);
  try {
    Checkpoint c(path, kShape, true);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace

TEST_CASE("Checkpoint: a whole file resumes, a torn tail is dropped", "[engine][checkpoint]") {
  const cdpr::test::TempDir dir;
  const std::string path = dir.file("run.bin");
  const std::vector<char> good = good_checkpoint(path);
  REQUIRE(good.size() == kHeader + 5 * kBlock);
  CHECK(Checkpoint(path, kShape, true).finished().size() == 5);
  for (std::size_t cut : {std::size_t{1}, std::size_t{8}, kBlock - 9, kBlock - 1}) {
    std::vector<char> torn(good.begin(), good.end() - static_cast<std::ptrdiff_t>(cut));
    write_bytes(path, torn);
    const Checkpoint resumed(path, kShape, true);
    INFO("cut " << cut << " bytes");
    CHECK(resumed.finished().size() == 4);
    CHECK(std::filesystem::file_size(path) == kHeader + 4 * kBlock);  // the torn block is truncated away
  }
}

TEST_CASE("Checkpoint: each damaged or foreign part of the header is refused", "[engine][checkpoint]") {
  const cdpr::test::TempDir dir;
  const std::string path = dir.file("run.bin");
  const std::vector<char> good = good_checkpoint(path);
  struct Case {
    const char* part;
    std::size_t offset;
    const char* message;
  };
  // A flipped bit anywhere in the header is caught: by the field's own check or the checksum.
  for (const Case& c : {Case{"magic", 0, "is not a cdpr checkpoint"}, Case{"version", 8, "has format version"},
                        Case{"record size", 12, "damaged header"}, Case{"key", 16, "damaged header"},
                        Case{"items", 24, "damaged header"}, Case{"chunk size", 32, "damaged header"},
                        Case{"build", 40, "damaged header"}, Case{"checksum", 48, "damaged header"}}) {
    std::vector<char> bad = good;
    bad[c.offset + 1] ^= 0x10;
    INFO(c.part);
    CHECK_THAT(refusal(path, bad), Contains(c.message) && Contains(path) && Contains("run without --resume"));
  }
  // Well-formed headers of other writers or studies.
  std::vector<char> old_format = good;
  put<std::uint32_t>(&old_format, 8, 1);
  CHECK_THAT(refusal(path, old_format), Contains("has format version 1, this cdpr reads version 2"));
  std::vector<char> other_build = good;
  put<std::uint64_t>(&other_build, 40, cdpr::engine::build_id() + 1);
  reseal(&other_build);
  CHECK_THAT(refusal(path, other_build), Contains("another build of cdpr") && Contains(cdpr::engine::build_description()));
  std::vector<char> other_study = good;
  put<std::uint64_t>(&other_study, 16, kShape.key + 1);
  reseal(&other_study);
  CHECK_THAT(refusal(path, other_study), Contains("belongs to a different study or settings"));
  std::vector<char> other_records = good;
  put<std::uint32_t>(&other_records, 12, 16);
  reseal(&other_records);
  CHECK_THAT(refusal(path, other_records), Contains("holds records of 16 bytes, this study writes 8"));
  CHECK_THAT(refusal(path, std::vector<char>(good.begin(), good.begin() + 20)), Contains("shorter than its 56-byte header"));
}

TEST_CASE("Checkpoint: a damaged block is refused, not dropped", "[engine][checkpoint]") {
  const cdpr::test::TempDir dir;
  const std::string path = dir.file("run.bin");
  const std::vector<char> good = good_checkpoint(path);
  const std::size_t block2 = kHeader + 2 * kBlock;
  struct Case {
    const char* part;
    std::size_t offset;
    const char* message;
  };
  for (const Case& c : {Case{"chunk index", block2, "fails its checksum"}, Case{"record count", block2 + 8, "is damaged at byte"},
                        Case{"a record", block2 + 16 + 333, "fails its checksum"},
                        Case{"the block checksum", block2 + kBlock - 3, "fails its checksum"},
                        Case{"the last block's record", kHeader + 4 * kBlock + 40, "fails its checksum"}}) {
    std::vector<char> bad = good;
    bad[c.offset] ^= 0x01;
    INFO(c.part);
    CHECK_THAT(refusal(path, bad), Contains(c.message) && Contains(path));
  }
  std::vector<char> out_of_range = good;
  put<std::uint64_t>(&out_of_range, block2, 10);  // there are chunks 0-9 only
  CHECK_THAT(refusal(path, out_of_range), Contains("block of chunk 10"));
  std::vector<char> twice = good;  // chunk 1's block where chunk 2's should be
  std::memcpy(twice.data() + block2, good.data() + kHeader + kBlock, kBlock);
  CHECK_THAT(refusal(path, twice), Contains("block of chunk 1"));
}
