#pragma once
// What the fast methods save and what they cost in accuracy, on the paper's robots, measured
// in one run: RW_max by the column search against every node, and the global index over
// RW_C by the paper's grid and the fast rule against a converged reference.

#include <nlohmann/json.hpp>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include "studies/index/global_index.hpp"
#include "studies/workspace/workspace_study.hpp"

namespace cdpr::paper {

struct BenchmarkSettings {
  std::size_t grid_points = 250000;  ///< the paper's grid (63^3 = 250 047 nodes)
  /// The fast rule; K = 0: kFastIndexCells or, where the equilibrium holds every cable,
  /// kEveryCableFastIndexCells (fast_index_cells).
  studies::IndexSettings fast{studies::IndexRule::kSurrogate, 0, 0, 1024};
  int reference_cells = 12;            ///< first K of the reference; doubled until it settles
  double reference_tolerance = 1e-5;   ///< m: the reference's last change is below this
  /// rad, the same for a rigid platform's orientation: a tenth of the fast rule's target
  /// (1e-4 rad), as the position's is a fifth of its 0.05 mm
  double reference_orientation_tolerance = 1e-5;
  double rw_spacing = 0.0;  ///< m; 0: kPointMassRwSpacing, or kRigidRwSpacing for a rigid platform
  /// The first of the robots: a point mass, the paper's tests 1-8 on CDPR4, SR* and DR* (Table
  /// 3's pulleys); a rigid platform, the same plan on the robot itself, then without pulleys.
  std::size_t robots = 0;  ///< 0: all
};

/// RW_max spacings by default, m: a rigid platform's solve costs more and CoGiRo's frame is
/// 40 times CDPR4's volume.
constexpr double kPointMassRwSpacing = 0.05, kRigidRwSpacing = 0.2;

/// @throws std::invalid_argument naming the value and its limit.
void validate(const BenchmarkSettings& settings);

/// K of the fast rule the benchmark runs: `cells`, or for 0 kEveryCableFastIndexCells where
/// the equilibrium holds every cable (as `cdpr study cogiro`) and kFastIndexCells elsewhere.
int fast_index_cells(const studies::StudyContext& ctx, int cells);

struct TimedIndex {
  studies::GlobalIndex index;
  double seconds = 0.0;
};

/// The surrogate rule refined (K doubled) until two successive indices differ by less than
/// the tolerance, or K would pass kMaxIndexCells.
struct ReferenceIndex {
  double index = 0.0;  ///< m, at the last K
  double orientation_index = std::numeric_limits<double>::quiet_NaN();  ///< rad (a rigid platform)
  int cells = 0;       ///< the last K
  double change = 0.0; ///< m, |I_K - I_{K/2}|
  double orientation_change = 0.0;  ///< rad, the same for the orientation index
  bool converged = false;
  std::size_t set_solves = 0;  ///< at the last K
};

struct IndexCase {
  std::string label;
  TimedIndex grid, fast;
  ReferenceIndex reference;
};

struct RwMaxCase {
  std::string label;
  studies::Workspace exhaustive, columns;
  double exhaustive_seconds = 0.0, columns_seconds = 0.0;
  bool same_box() const;
};

struct Benchmark {
  BenchmarkSettings settings;
  int threads = 0;
  bool every_cable = false;  ///< the equilibrium holds every cable: the fast rule is a lattice rule
  core::AxisBox rw_c;  ///< the intersection of the eight tests' RW_max (every node); a rigid platform: the largest box feasible for all
  std::vector<RwMaxCase> rw_max;
  std::vector<IndexCase> index;
};

/// Runs every method on ctx.robot's settings (cable, mass; ctx.stages unused: everything is
/// measured). @throws std::invalid_argument for invalid settings.
Benchmark run_benchmark(const studies::StudyContext& ctx, const BenchmarkSettings& settings);

nlohmann::json benchmark_json(const Benchmark& benchmark);
void print_benchmark(std::ostream& out, const Benchmark& benchmark);

}  // namespace cdpr::paper
