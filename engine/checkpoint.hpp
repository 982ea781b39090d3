#pragma once
// Append-only checkpoint of finished chunks of a run, so that an interrupted (or killed)
// run resumes without losing finished work. Records are fixed-size blobs of bytes: the
// engine stores trivially copyable records, whatever they describe.
//
// File: a header (magic, format version, record size, run key, item count, chunk size, the
// writer's build, a checksum of these), then one block per finished chunk: chunk index,
// record count, the records' bytes, and an FNV-1a checksum. A block cut short at the end of
// the file (a kill while writing) is dropped; anything else that does not match (another
// build, study or format version, a damaged header or block) is refused with a message.

#include <cstdint>
#include <cstdio>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace cdpr::engine {

/// Refuses a checkpoint file (this engine checkpoint or a stage file) with `why`, naming it
/// and the way out. @throws std::invalid_argument
[[noreturn]] void refuse_checkpoint(const std::string& path, const std::string& why);

/// What a checkpoint must match to be reused.
struct CheckpointShape {
  std::uint64_t key = 0;        ///< hash of the run's inputs
  std::size_t items = 0;        ///< records in the whole run
  std::size_t chunk_size = 0;   ///< records per chunk (the last may hold fewer)
  std::size_t record_size = 0;  ///< bytes per record
};

class Checkpoint {
 public:
  /// Opens `path`. With `resume`, keeps the blocks of an existing file of the same shape and
  /// build (std::invalid_argument naming the file and what differs or is damaged
  /// otherwise); without, starts a new file.
  Checkpoint(std::string path, const CheckpointShape& shape, bool resume);
  ~Checkpoint();
  Checkpoint(const Checkpoint&) = delete;
  Checkpoint& operator=(const Checkpoint&) = delete;

  /// Chunks loaded from a previous run, by chunk index: the records' bytes.
  const std::map<std::size_t, std::vector<unsigned char>>& finished() const { return finished_; }

  /// Appends a finished chunk of `count` records and flushes it to the OS (thread-safe).
  void append(std::size_t chunk, const void* records, std::size_t count);

  /// Deletes the file (the run completed and wrote its outputs).
  void remove();

 private:
  void load(const CheckpointShape& shape);

  std::string path_;
  CheckpointShape shape_;
  std::FILE* file_ = nullptr;
  long valid_end_ = 0;
  std::map<std::size_t, std::vector<unsigned char>> finished_;
  std::mutex mutex_;
};

}  // namespace cdpr::engine
