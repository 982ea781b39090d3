#include "engine/checkpoint.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <stdexcept>

#include "engine/hash.hpp"

namespace cdpr::engine {

namespace {

constexpr std::uint64_t kMagic = 0x31544b4350524443ULL;  // "CDPRCKT1"
constexpr std::uint32_t kVersion = 1;

struct Header {
  std::uint64_t magic = kMagic;
  std::uint32_t version = kVersion;
  std::uint32_t record_size = 0;
  std::uint64_t key = 0;
  std::uint64_t points = 0;
  std::uint64_t chunk_size = 0;
};

struct BlockHeader {
  std::uint64_t chunk = 0;
  std::uint64_t count = 0;
};

Header header_of(const CheckpointShape& shape) {
  Header h;
  h.record_size = static_cast<std::uint32_t>(shape.record_size);
  h.key = shape.key;
  h.points = shape.items;
  h.chunk_size = shape.chunk_size;
  return h;
}

bool same_header(const Header& a, const Header& b) {
  return a.magic == b.magic && a.version == b.version && a.record_size == b.record_size &&
         a.key == b.key && a.points == b.points && a.chunk_size == b.chunk_size;
}

std::uint64_t block_checksum(const BlockHeader& block, const void* bytes, std::size_t size) {
  return fnv1a(bytes, size, fnv1a(&block, sizeof block));
}

}  // namespace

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

void Checkpoint::load(const CheckpointShape& shape) {
  std::FILE* in = std::fopen(path_.c_str(), "rb");
  if (!in) throw std::invalid_argument(fmt::format("cannot read checkpoint \"{}\"", path_));
  Header found;
  if (std::fread(&found, sizeof found, 1, in) != 1 || !same_header(found, header_of(shape))) {
    std::fclose(in);
    throw std::invalid_argument(fmt::format(
        "checkpoint \"{}\" belongs to a different study or settings; delete it or run "
        "without --resume",
        path_));
  }
  valid_end_ = static_cast<long>(sizeof(Header));
  for (;;) {
    BlockHeader block;
    if (std::fread(&block, sizeof block, 1, in) != 1) break;
    if (block.count > shape.chunk_size || block.chunk * shape.chunk_size >= shape.items) break;
    std::vector<unsigned char> bytes(block.count * shape.record_size);
    std::uint64_t checksum = 0;
    if (std::fread(bytes.data(), 1, bytes.size(), in) != bytes.size()) break;
    if (std::fread(&checksum, sizeof checksum, 1, in) != 1) break;
    if (checksum != block_checksum(block, bytes.data(), bytes.size())) break;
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
