#pragma once
// Counts of study points by status: every aggregate says what it left out, and why.

#include <array>
#include <cstddef>
#include <vector>

#include "studies/evaluation/point_record.hpp"

namespace cdpr::studies {

struct StatusCounts {
  std::array<std::size_t, kPointStatusCount> by_status{};
  /// Feasible points whose set pushes (a tension <= 0): counted in kConverged too.
  std::size_t pushing = 0;
  std::size_t feasible() const { return of(PointStatus::kConverged); }
  std::size_t of(PointStatus status) const { return by_status[static_cast<std::size_t>(status)]; }
  std::size_t total() const;
  /// Counts one point of `status`; `set_pushes`: its set pushes (counted only when feasible).
  void add(PointStatus status, bool set_pushes) {
    ++by_status[static_cast<std::size_t>(status)];
    pushing += status == PointStatus::kConverged && set_pushes;
  }
};

StatusCounts count_statuses(const std::vector<PointRecord>& records);

}  // namespace cdpr::studies
