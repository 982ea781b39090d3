#pragma once
// Settings of one parallel run of the engine.

#include <cstddef>
#include <string>

namespace cdpr::engine {

/// What a run did: items taken from the checkpoint and items evaluated now.
struct EngineReport {
  std::size_t resumed = 0;
  std::size_t evaluated = 0;
};

struct EngineOptions {
  int threads = 0;               ///< 0: all cores
  bool progress = false;         ///< draw progress on stderr
  std::string label = "points";  ///< progress label
  std::string unit = "points";   ///< what the items are, in the progress line
  std::string checkpoint;        ///< checkpoint file; empty: none
  bool resume = false;           ///< reuse the checkpoint's finished chunks
  /// Items per chunk; 0: by the item count alone (chunk_size_for), so that a few thousand
  /// items still spread over every thread.
  std::size_t chunk_size = 0;
  /// Items may start from the item before them (the study's points along a grid line, a path,
  /// a plane), in tiles of kWarmTile from each chunk's start; false: every item starts cold.
  bool warm_starts = true;
  /// Tests only: request an interruption once this many chunks have finished (0: never).
  std::size_t interrupt_after_chunks = 0;
  EngineReport* report = nullptr;  ///< filled when not null
};

/// Items per warm-start tile: the first of each, counted from each chunk's start, starts cold.
/// With a chunk size that is a multiple of it (the default) the tiles lie at the same items
/// whatever the threads or ranks; with another, ranks take whole chunks.
constexpr std::size_t kWarmTile = 64;

/// The automatic chunk size: about kChunksWanted chunks of whole warm-start tiles, at most
/// kLargestChunk items. It depends on the item count alone, never on the threads or ranks,
/// and the tiles stay at the same items whatever it is (a multiple of kWarmTile).
constexpr std::size_t kChunksWanted = 32;
constexpr std::size_t kLargestChunk = 4096;
std::size_t chunk_size_for(std::size_t items);
/// The options' chunk size for `items` items: theirs, or chunk_size_for(items).
std::size_t chunk_size(const EngineOptions& options, std::size_t items);

/// Largest --threads accepted (far beyond any machine's cores, small enough to be a typo).
constexpr int kMaxThreads = 4096;

/// @throws std::invalid_argument naming --threads and the limit.
void validate(const EngineOptions& options);

}  // namespace cdpr::engine
