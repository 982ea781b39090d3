#pragma once
// The warm starts of one engine chunk (docs/performance.md "Warm starts"): each point starts
// from the points solved just before it (core::Command::warm, warm_second) when the one before
// lies within the neighbour distance. The chain restarts cold at every kWarmTile-th point
// from the chunk's start, so that the bits do not depend on the thread or rank count, and at
// a point not solved (outside the frame).

#include <cstddef>
#include <vector>

#include "core/equilibrium/equilibrium_model.hpp"
#include "engine/engine_options.hpp"

namespace cdpr::studies {

/// A point starts from the one before it only when that one is this near, m: the grids' and
/// paths' neighbours, not the next row's first node or an adaptive batch's next block.
inline constexpr double kWarmNeighbour = 0.25;
/// The same for the every-cable index's lattice points in their boustrophedon order
/// (sensitivity::boustrophedon_order), m: on CoGiRo's RW_C at K = 8 they are 0.86 m apart at
/// the median and 2.0 m at the 90th percentile.
inline constexpr double kLatticeNeighbour = 2.0;

class WarmChain {
 public:
  /// For the chunk starting at `begin`; no warm start at all when !engine.warm_starts.
  WarmChain(const engine::EngineOptions& engine, std::size_t begin, double neighbour = kWarmNeighbour)
      : enabled_(engine.warm_starts), begin_(begin), neighbour_(neighbour) {}

  /// Points the command for points[i] at its neighbours (the points solved just before i).
  void prepare(const std::vector<core::Vec3>& points, std::size_t i, core::Command* command);
  /// Where points[i]'s equilibrium is solved (storage reused from point to point).
  core::Equilibrium* solving() { return &current_; }
  /// After solving(): it becomes the next point's neighbour.
  void solved();
  /// A point not solved: the next starts cold.
  void broken() { solved_ = 0; }

 private:
  bool enabled_;
  std::size_t begin_;
  double neighbour_;
  core::Equilibrium current_, before_, second_;
  int solved_ = 0;  // points just before this one solved in this tile: before_, then second_
};

}  // namespace cdpr::studies
