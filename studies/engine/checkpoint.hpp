#pragma once
// Append-only checkpoint of finished chunks of a study, so that an interrupted (or killed)
// run resumes without losing finished work.
//
// File: a header (magic, format version, study key, point count, chunk size), then one
// block per finished chunk: chunk index, record count, the records as raw bytes, and an
// FNV-1a checksum. A block cut short by a kill fails its checksum and is dropped.

#include <cstdint>
#include <cstdio>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "studies/engine/point_record.hpp"

namespace cdpr::studies {

/// 64-bit FNV-1a, for study keys and block checksums.
std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t seed = 0xcbf29ce484222325ULL);

class Checkpoint {
 public:
  /// Opens `path`. With `resume`, keeps the valid blocks of an existing file with the same
  /// key and sizes (and throws std::invalid_argument naming the file if the key differs);
  /// without, starts a new file.
  Checkpoint(std::string path, std::uint64_t key, std::size_t points, std::size_t chunk_size,
             bool resume);
  ~Checkpoint();
  Checkpoint(const Checkpoint&) = delete;
  Checkpoint& operator=(const Checkpoint&) = delete;

  /// Chunks loaded from a previous run, by chunk index.
  const std::map<std::size_t, std::vector<PointRecord>>& finished() const { return finished_; }

  /// Appends a finished chunk and flushes it to the OS (thread-safe).
  void append(std::size_t chunk, const PointRecord* records, std::size_t count);

  /// Deletes the file (the study completed and wrote its outputs).
  void remove();

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  std::map<std::size_t, std::vector<PointRecord>> finished_;
  std::mutex mutex_;
};

}  // namespace cdpr::studies
