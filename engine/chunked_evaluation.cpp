#include "engine/chunked_evaluation.hpp"

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <cstring>
#include <memory>
#include <optional>
#include <stdexcept>

#include "engine/checkpoint.hpp"
#include "engine/interruption.hpp"
#include "engine/progress.hpp"
#include "engine/thread_hand_over.hpp"

namespace cdpr::engine {

std::size_t chunk_size_for(std::size_t items) {
  const std::size_t tiles = (items + kChunksWanted * kWarmTile - 1) / (kChunksWanted * kWarmTile);
  return std::min(kLargestChunk, std::max<std::size_t>(1, tiles) * kWarmTile);
}

std::size_t chunk_size(const EngineOptions& options, std::size_t items) {
  return options.chunk_size > 0 ? options.chunk_size : chunk_size_for(items);
}

void validate(const EngineOptions& options) {
  if (options.threads < 0 || options.threads > kMaxThreads) {
    throw std::invalid_argument(fmt::format(
        "--threads = {} must be between 1 and {} (or 0 for all cores)", options.threads, kMaxThreads));
  }
}

namespace detail {

namespace {

// Copies the checkpoint's finished chunks into place; returns how many records they hold.
std::size_t restore(const Checkpoint& checkpoint, std::size_t chunk_size, std::size_t record_size,
                    unsigned char* records, std::vector<char>* done) {
  std::size_t restored = 0;
  for (const auto& [chunk, bytes] : checkpoint.finished()) {
    std::memcpy(records + chunk * chunk_size * record_size, bytes.data(), bytes.size());
    (*done)[chunk] = 1;
    restored += bytes.size() / record_size;
  }
  return restored;
}

}  // namespace

void run_chunks(const EngineOptions& options, std::size_t items, std::uint64_t key,
                std::size_t record_size, void* records,
                const std::function<void(std::size_t begin, std::size_t end)>& evaluate) {
  validate(options);
  const std::size_t chunk_size = engine::chunk_size(options, items);
  const std::size_t chunks = (items + chunk_size - 1) / chunk_size;
  std::optional<tbb::global_control> threads;
  if (options.threads > 0) {
    threads.emplace(tbb::global_control::max_allowed_parallelism,
                    static_cast<std::size_t>(options.threads));
  }
  install_interrupt_handlers();

  auto* bytes = static_cast<unsigned char*>(records);
  std::vector<char> done(chunks, 0);
  std::unique_ptr<Checkpoint> checkpoint;
  std::size_t resumed = 0;
  if (!options.checkpoint.empty()) {
    checkpoint = std::make_unique<Checkpoint>(
        options.checkpoint, CheckpointShape{key, items, chunk_size, record_size}, options.resume);
    resumed = restore(*checkpoint, chunk_size, record_size, bytes, &done);
  }

  Progress progress(options.label, items, options.progress, options.unit);
  progress.resumed(resumed);
  std::atomic<std::size_t> finished_chunks{0};
  std::atomic<std::size_t> evaluated{0};
  parallel_for_handed_over(
      tbb::blocked_range<std::size_t>(0, chunks, 1),
      [&](const tbb::blocked_range<std::size_t>& range) {
        for (std::size_t chunk = range.begin(); chunk != range.end(); ++chunk) {
          if (done[chunk] || interrupt_requested()) continue;
          const std::size_t begin = chunk * chunk_size;
          const std::size_t end = std::min(items, begin + chunk_size);
          evaluate(begin, end);
          if (checkpoint) checkpoint->append(chunk, bytes + begin * record_size, end - begin);
          progress.advance(end - begin);
          evaluated += end - begin;
          const std::size_t n = ++finished_chunks;
          if (options.interrupt_after_chunks > 0 && n >= options.interrupt_after_chunks) {
            request_interrupt();
          }
        }
      },
      tbb::simple_partitioner());

  if (options.report) *options.report = {resumed, evaluated.load()};
  if (interrupt_requested()) {
    clear_interrupt();
    throw Interrupted(fmt::format(
        "interrupted: {} finished chunks are kept in {}; run the same command with --resume "
        "to go on",
        finished_chunks.load() + (checkpoint ? checkpoint->finished().size() : 0),
        options.checkpoint.empty() ? "no checkpoint (none was requested)" : options.checkpoint));
  }
}

}  // namespace detail

}  // namespace cdpr::engine
