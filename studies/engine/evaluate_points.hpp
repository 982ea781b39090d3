#pragma once
// The study engine: evaluates many desired poses in parallel (TBB), with progress, Ctrl-C
// and resume. Results depend only on the inputs, never on the thread count: every point is
// solved on its own from its own p_des (as `cdpr point` does), and written to its own slot.

#include <cstdint>
#include <string>
#include <vector>

#include "studies/engine/point_record.hpp"

namespace cdpr::studies {

/// What a run did: points taken from the checkpoint and points evaluated now.
struct EngineReport {
  std::size_t resumed_points = 0;
  std::size_t evaluated_points = 0;
};

struct EngineOptions {
  int threads = 0;               ///< 0: all cores
  bool progress = false;         ///< draw progress on stderr
  std::string label = "points";  ///< progress label
  std::string checkpoint;        ///< checkpoint file; empty: none
  bool resume = false;           ///< reuse the checkpoint's finished chunks
  std::size_t chunk_size = 4096;
  /// Tests only: request an interruption once this many chunks have finished (0: never).
  std::size_t interrupt_after_chunks = 0;
  EngineReport* report = nullptr;  ///< filled when not null
};

/// Evaluates every point (nodes outside the frame get kOutsideFrame, not evaluated).
/// @throws Interrupted when stopped by a signal; finished chunks are in the checkpoint.
std::vector<PointRecord> evaluate_points(const core::Robot& robot,
                                         const std::vector<core::Vec3>& points,
                                         const core::EvaluationOptions& options,
                                         const EngineOptions& engine);

/// Key of a study's inputs: robot, model and solver options, and the points themselves.
std::uint64_t study_key(const core::Robot& robot, const core::EvaluationOptions& options,
                        const std::vector<core::Vec3>& points);

/// Counts of records by status, for the "excluded and why" lines of every aggregate.
struct StatusCounts {
  std::array<std::size_t, kPointStatusCount> by_status{};
  std::size_t feasible() const { return by_status[0]; }
  std::size_t total() const;
};
StatusCounts count_statuses(const std::vector<PointRecord>& records);

}  // namespace cdpr::studies
