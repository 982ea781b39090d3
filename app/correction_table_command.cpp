#include "app/correction_table_command.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <array>
#include <stdexcept>

#include "engine/progress.hpp"
#include "studies/compensation/table_output.hpp"
#include "studies/text_input.hpp"

namespace cdpr::app {

namespace {

constexpr double kGiB = 1024.0 * 1024 * 1024;
constexpr double kTarget = 1e-4;  // m: the pose error the reported spacing would give
// The table's spacing and two coarser ones, nested in it, for the measured order.
constexpr std::array<int, 3> kFactors = {1, 2, 4};

engine::EngineOptions engine_options(const CorrectionTableFlags& flags, const std::string& label) {
  engine::EngineOptions e;
  e.threads = flags.threads;
  e.progress = !flags.quiet && engine::Progress::stderr_is_terminal();
  e.label = label;
  e.unit = "nodes";
  return e;
}

}  // namespace

void add_correction_table_flags(CLI::App& cmd, CorrectionTableFlags* flags) {
  cmd.add_option("--grid", flags->spacing, "correction table: node spacing, m (with --box and --out)");
  cmd.add_option("--box", flags->box, "correction table: the box MIN:MAX, each X,Y,Z in m, inside the frame");
  cmd.add_option("--out", flags->out, "correction table: output folder (corrections.csv, table.json, corrections.h)")
      ->capture_default_str();
  cmd.add_option("--threads", flags->threads, "correction table: worker threads (0: all cores)")->check(CLI::Range(0, 4096));
  cmd.add_option("--max-memory", flags->max_memory_gib, "correction table: largest table held, GiB")
      ->check(CLI::PositiveNumber)->capture_default_str();
  cmd.add_option("--samples", flags->samples, "correction table: cell centres checked per spacing")
      ->check(CLI::Range(1, 1000000))->capture_default_str();
  cmd.add_flag("--quiet", flags->quiet, "correction table: no progress on stderr");
}

int run_correction_table(const core::Robot& robot, const core::EvaluationOptions& options,
                         const CorrectionTableFlags& flags, std::ostream& out) {
  if (flags.box.empty()) throw std::invalid_argument("--grid needs --box MIN:MAX (the table's box, m)");
  const core::AxisBox box = studies::parse_box(flags.box);
  const core::GridSpec grid = studies::make_table_grid(robot, box, *flags.spacing, kFactors.back());
  const double budget = flags.max_memory_gib * kGiB;
  // The tables at 1, 2 and 4 times the spacing are held together: 1 + 1/8 + 1/64 of the finest.
  engine::require_memory("the correction tables", static_cast<double>(grid.size()) * (1.0 + 1.0 / 8 + 1.0 / 64),
                         sizeof(studies::TableRecord), budget);
  std::vector<studies::CorrectionTable> tables;
  for (int factor : kFactors) {
    const core::GridSpec g = studies::coarser_grid(box, grid, factor);
    tables.push_back(studies::build_correction_table(
        robot, box, g, options, engine_options(flags, fmt::format("table at {:g} m", g.spacing.maxCoeff())), budget));
  }
  std::vector<studies::InterpolationError> errors;
  for (const studies::CorrectionTable& table : tables) {
    errors.push_back(studies::measure_interpolation_error(robot, table, options, flags.samples));
  }
  const studies::CorrectionTable& finest = tables.front();
  const studies::InterpolationStudy study = studies::interpolation_study(errors, kTarget);
  studies::write_correction_table(flags.out, robot, options, finest, study);
  fmt::print(out, "correction table: {} x {} x {} nodes, spacing {:.4g} m, written to {}\n", grid.n[0], grid.n[1],
             grid.n[2], grid.spacing.maxCoeff(), flags.out);
  for (const studies::InterpolationError& e : study.errors) {
    fmt::print(out, "  spacing {:.4g} m: {} centres, largest length error {:.4f} mm, pose error max {:.4f} mm, rms {:.4f} mm{}\n",
               e.spacing.maxCoeff(), e.points, e.max_length_error * 1e3, e.max_pose_error * 1e3, e.rms_pose_error * 1e3,
               e.failed > 0 ? fmt::format(", {} not feasible", e.failed) : "");
  }
  std::string orders;
  for (double o : study.orders) orders += fmt::format("{}{:.2f}", orders.empty() ? "" : ", ", o);
  fmt::print(out, "  measured order {} (trilinear: 2); spacing for {:.1f} mm at order 2: {:.4g} m\n", orders, kTarget * 1e3,
             study.spacing_for_target);
  return 0;
}

}  // namespace cdpr::app
