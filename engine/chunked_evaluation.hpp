#pragma once
// The engine: evaluates many independent items in parallel (TBB) in fixed chunks, with
// progress, Ctrl-C and resume from a checkpoint. Results depend only on the inputs, never
// on the thread count: every item is evaluated on its own and written to its own slot.

#include <cstdint>
#include <functional>
#include <type_traits>
#include <vector>

#include "engine/engine_options.hpp"

namespace cdpr::engine {

namespace detail {

/// Restores the finished chunks of the checkpoint into `records` (record_size bytes each),
/// then calls evaluate(begin, end) for every other chunk, in parallel, appending each to the
/// checkpoint once done. @throws Interrupted when stopped by a signal.
void run_chunks(const EngineOptions& options, std::size_t items, std::uint64_t key,
                std::size_t record_size, void* records,
                const std::function<void(std::size_t begin, std::size_t end)>& evaluate);

}  // namespace detail

/// Evaluates `items` records: evaluate(begin, end, out) fills out[0 .. end - begin) for the
/// items [begin, end) and may keep per-call scratch (a chunk runs on one thread). `key`
/// identifies the inputs, so that a checkpoint of other inputs is refused.
/// Record is a plain aggregate of numbers without padding: checkpoints store its bytes.
/// @throws Interrupted when stopped by a signal; finished chunks are in the checkpoint.
template <typename Record, typename EvaluateRange>
std::vector<Record> evaluate_chunks(std::size_t items, std::uint64_t key,
                                    const EngineOptions& options, EvaluateRange&& evaluate) {
  static_assert(std::is_standard_layout_v<Record>, "checkpoints store the records' bytes");
  std::vector<Record> records(items);
  detail::run_chunks(options, items, key, sizeof(Record), records.data(),
                     [&](std::size_t begin, std::size_t end) {
                       evaluate(begin, end, records.data() + begin);
                     });
  return records;
}

}  // namespace cdpr::engine
