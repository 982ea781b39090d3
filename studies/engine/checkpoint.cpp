#include "studies/engine/checkpoint.hpp"

#include <fmt/format.h>

#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace cdpr::studies {

namespace {

constexpr std::uint64_t kMagic = 0x31544b4350524443ULL;  // "CDPRCKT1"
constexpr std::uint32_t kVersion = 1;

struct Header {
  std::uint64_t magic = kMagic;
  std::uint32_t version = kVersion;
  std::uint32_t record_size = sizeof(PointRecord);
  std::uint64_t key = 0;
  std::uint64_t points = 0;
  std::uint64_t chunk_size = 0;
};

struct BlockHeader {
  std::uint64_t chunk = 0;
  std::uint64_t count = 0;
};

}  // namespace

std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t seed) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  std::uint64_t h = seed;
  for (std::size_t i = 0; i < size; ++i) {
    h ^= bytes[i];
    h *= 0x100000001b3ULL;
  }
  return h;
}

Checkpoint::Checkpoint(std::string path, std::uint64_t key, std::size_t points,
                       std::size_t chunk_size, bool resume)
    : path_(std::move(path)) {
  Header expected;
  expected.key = key;
  expected.points = points;
  expected.chunk_size = chunk_size;
  long valid_end = static_cast<long>(sizeof(Header));
  bool reuse = false;
  if (resume && std::filesystem::exists(path_)) {
    std::FILE* in = std::fopen(path_.c_str(), "rb");
    if (!in) throw std::invalid_argument(fmt::format("cannot read checkpoint \"{}\"", path_));
    Header found;
    const bool header_ok = std::fread(&found, sizeof found, 1, in) == 1 &&
                           found.magic == kMagic && found.version == kVersion &&
                           found.record_size == sizeof(PointRecord);
    if (!header_ok || found.key != key || found.points != points ||
        found.chunk_size != chunk_size) {
      std::fclose(in);
      throw std::invalid_argument(fmt::format(
          "checkpoint \"{}\" belongs to a different study or settings; delete it or run "
          "without --resume",
          path_));
    }
    for (;;) {
      BlockHeader block;
      if (std::fread(&block, sizeof block, 1, in) != 1) break;
      if (block.count > chunk_size || block.chunk * chunk_size >= points) break;
      std::vector<PointRecord> records(block.count);
      std::uint64_t checksum = 0;
      if (std::fread(records.data(), sizeof(PointRecord), block.count, in) != block.count) break;
      if (std::fread(&checksum, sizeof checksum, 1, in) != 1) break;
      if (checksum != fnv1a(records.data(), records.size() * sizeof(PointRecord),
                            fnv1a(&block, sizeof block))) {
        break;
      }
      finished_[block.chunk] = std::move(records);
      valid_end = std::ftell(in);
    }
    std::fclose(in);
    reuse = true;
  }
  if (reuse) {
    std::filesystem::resize_file(path_, static_cast<std::uintmax_t>(valid_end));  // drop a torn tail
    file_ = std::fopen(path_.c_str(), "ab");
  } else {
    const std::filesystem::path parent = std::filesystem::path(path_).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent);
    file_ = std::fopen(path_.c_str(), "wb");
    if (file_) std::fwrite(&expected, sizeof expected, 1, file_);
  }
  if (!file_) throw std::invalid_argument(fmt::format("cannot write checkpoint \"{}\"", path_));
  std::fflush(file_);
}

Checkpoint::~Checkpoint() {
  if (file_) std::fclose(file_);
}

void Checkpoint::append(std::size_t chunk, const PointRecord* records, std::size_t count) {
  BlockHeader block;
  block.chunk = chunk;
  block.count = count;
  const std::uint64_t checksum =
      fnv1a(records, count * sizeof(PointRecord), fnv1a(&block, sizeof block));
  std::lock_guard<std::mutex> lock(mutex_);
  std::fwrite(&block, sizeof block, 1, file_);
  std::fwrite(records, sizeof(PointRecord), count, file_);
  std::fwrite(&checksum, sizeof checksum, 1, file_);
  std::fflush(file_);
}

void Checkpoint::remove() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (file_) std::fclose(file_);
  file_ = nullptr;
  std::filesystem::remove(path_);
}

}  // namespace cdpr::studies
