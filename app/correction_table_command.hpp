#pragma once
// `cdpr compensate --grid SPACING --box MIN:MAX --out DIR`: the correction table a controller
// interpolates, and the interpolation error measured at three spacings.

#include <CLI/CLI.hpp>
#include <optional>
#include <ostream>
#include <string>

#include "core/three_cable/point_evaluation.hpp"

namespace cdpr::app {

struct CorrectionTableFlags {
  std::optional<double> spacing;  ///< --grid, m
  std::string box;                ///< "x,y,z:x,y,z", m
  std::string out = "out/compensation-table";
  int threads = 0;
  double max_memory_gib = 4.0;
  int samples = 2000;             ///< cell centres per spacing where the interpolation is checked
  bool quiet = false;
};

void add_correction_table_flags(CLI::App& cmd, CorrectionTableFlags* flags);

/// Validates everything (the box in the frame, the spacing, the memory), then builds the
/// table, measures its interpolation error and writes it. Returns the exit code (0).
int run_correction_table(const core::Robot& robot, const core::EvaluationOptions& options,
                         const CorrectionTableFlags& flags, std::ostream& out);

}  // namespace cdpr::app
