#include "engine/checkpoint.hpp"

#include <fmt/format.h>

#include <cstddef>
#include <filesystem>
#include <stdexcept>

#include "engine/build_id.hpp"
#include "engine/hash.hpp"

namespace cdpr::engine {

namespace {

constexpr std::uint64_t kMagic = 0x31544b4350524443ULL;  // "CDPRCKT1"
constexpr std::uint32_t kVersion = 2;  // 2: the build and a checksum of the header

struct Header {
  std::uint64_t magic = kMagic;
  std::uint32_t version = kVersion;
  std::uint32_t record_size = 0;
  std::uint64_t key = 0;
  std::uint64_t points = 0;
  std::uint64_t chunk_size = 0;
  std::uint64_t build = 0;     ///< engine::build_id() of the writer
  std::uint64_t checksum = 0;  ///< FNV-1a of the fields above
};
static_assert(sizeof(Header) == 56, "the header is written as bytes: no padding");

struct BlockHeader {
  std::uint64_t chunk = 0;
  std::uint64_t count = 0;
};

std::uint64_t header_checksum(const Header& h) { return fnv1a(&h, offsetof(Header, checksum)); }

Header header_of(const CheckpointShape& shape) {
  Header h;
  h.record_size = static_cast<std::uint32_t>(shape.record_size);
  h.key = shape.key;
  h.points = shape.items;
  h.chunk_size = shape.chunk_size;
  h.build = build_id();
  h.checksum = header_checksum(h);
  return h;
}

std::uint64_t block_checksum(const BlockHeader& block, const void* bytes, std::size_t size) {
  return fnv1a(bytes, size, fnv1a(&block, sizeof block));
}

// Why a header read from a file cannot be resumed with `expected`, or "" when it can.
std::string header_problem(const Header& found, const Header& expected) {
  if (found.magic != kMagic) return "is not a cdpr checkpoint";
  if (found.version != kVersion) {
    return fmt::format("has format version {}, this cdpr reads version {}", found.version, kVersion);
  }
  if (found.checksum != header_checksum(found)) return "has a damaged header (checksum)";
  if (found.build != expected.build) return fmt::format("was written by another build of cdpr (this one: {})", build_description());
  if (found.record_size != expected.record_size) {
    return fmt::format("holds records of {} bytes, this study writes {}", found.record_size, expected.record_size);
  }
  if (found.key != expected.key || found.points != expected.points || found.chunk_size != expected.chunk_size) {
    return "belongs to a different study or settings";
  }
  return "";
}

}  // namespace

void refuse_checkpoint(const std::string& path, const std::string& why) {
  throw std::invalid_argument(fmt::format("checkpoint \"{}\" {}; delete it or run without --resume", path, why));
}

Checkpoint::Checkpoint(std::string path, const CheckpointShape& shape, bool resume)
    : path_(std::move(path)), shape_(shape) {
  const bool reuse = resume && std::filesystem::exists(path_);
  if (reuse) {
    load(shape);
    std::filesystem::resize_file(path_, static_cast<std::uintmax_t>(valid_end_));  // drop a torn tail
    file_ = std::fopen(path_.c_str(), "ab");
  } else {
    const std::filesystem::path parent = std::filesystem::path(path_).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent);
    file_ = std::fopen(path_.c_str(), "wb");
    const Header header = header_of(shape);
    if (file_) std::fwrite(&header, sizeof header, 1, file_);
  }
  if (!file_) throw std::invalid_argument(fmt::format("cannot write checkpoint \"{}\"", path_));
  std::fflush(file_);
}

// A block cut short at the end of the file is the torn tail of a kill: dropped. A block
// that is whole but wrong (its checksum, its chunk, its size) is damage: refused.
void Checkpoint::load(const CheckpointShape& shape) {
  std::FILE* in = std::fopen(path_.c_str(), "rb");
  if (!in) throw std::invalid_argument(fmt::format("cannot read checkpoint \"{}\"", path_));
  const auto fail = [&](const std::string& why) {
    std::fclose(in);
    refuse_checkpoint(path_, why);
  };
  Header found;
  if (std::fread(&found, sizeof found, 1, in) != 1) fail(fmt::format("is shorter than its {}-byte header", sizeof(Header)));
  if (const std::string problem = header_problem(found, header_of(shape)); !problem.empty()) fail(problem);
  valid_end_ = static_cast<long>(sizeof(Header));
  const std::size_t chunks = shape.chunk_size == 0 ? 0 : (shape.items + shape.chunk_size - 1) / shape.chunk_size;
  for (;;) {
    BlockHeader block;
    if (std::fread(&block, sizeof block, 1, in) != 1) break;
    const std::size_t expected = block.chunk + 1 < chunks ? shape.chunk_size : shape.items - (chunks - 1) * shape.chunk_size;
    if (block.chunk >= chunks || block.count != expected || finished_.count(block.chunk) != 0) {
      fail(fmt::format("is damaged at byte {} (block of chunk {} with {} records)", valid_end_, block.chunk, block.count));
    }
    std::vector<unsigned char> bytes(block.count * shape.record_size);
    std::uint64_t checksum = 0;
    if (std::fread(bytes.data(), 1, bytes.size(), in) != bytes.size()) break;
    if (std::fread(&checksum, sizeof checksum, 1, in) != 1) break;
    if (checksum != block_checksum(block, bytes.data(), bytes.size())) {
      fail(fmt::format("is damaged at byte {} (chunk {} fails its checksum)", valid_end_, block.chunk));
    }
    finished_[block.chunk] = std::move(bytes);
    valid_end_ = std::ftell(in);
  }
  std::fclose(in);
}

Checkpoint::~Checkpoint() {
  if (file_) std::fclose(file_);
}

void Checkpoint::append(std::size_t chunk, const void* records, std::size_t count) {
  BlockHeader block;
  block.chunk = chunk;
  block.count = count;
  const std::size_t size = count * shape_.record_size;
  const std::uint64_t checksum = block_checksum(block, records, size);
  std::lock_guard<std::mutex> lock(mutex_);
  std::fwrite(&block, sizeof block, 1, file_);
  std::fwrite(records, 1, size, file_);
  std::fwrite(&checksum, sizeof checksum, 1, file_);
  std::fflush(file_);
}

void Checkpoint::remove() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (file_) std::fclose(file_);
  file_ = nullptr;
  std::filesystem::remove(path_);
}

}  // namespace cdpr::engine
