#pragma once
// `cdpr study robots`: the paper's question (do the pulleys move the platform, and does DR
// beat SR?) asked of the field's robots: CASPR's single-body spatial models
// (examples/caspr/) and cdpr's presets. Each robot's RW_max is the standard model's (joint
// none, under the controller that fits the robot: standard where it hangs below its pulleys,
// pretensioned where it is fully constrained, MODEL.md §11). Over a grid of it, the mean
// position and orientation errors with no pulleys (the cables' elasticity alone) and with the
// paper's SR and DR pulleys, wherever the solver finds the equilibrium near the desired pose,
// and how many of those nodes stay within the tension limits.

#include <optional>
#include <string>
#include <vector>

#include "studies/index/global_index.hpp"
#include "studies/study_context.hpp"

namespace cdpr::paper {

struct RobotsSettings {
  std::string caspr_dir = "examples/caspr";  ///< CASPR's files (…_bodies.xml, …_cables.xml)
  int rw_nodes = 13;                          ///< RW_max grid nodes along the frame's longest side
  std::size_t index_points = 729;             ///< grid index N (9^3)
  double min_tension = 20.0;                  ///< N: the pretensioned controller's lower bound
  double lever_arm = 0.100, radius = 0.0665;  ///< the paper's pulley (§3), m
};

/// One robot of the study and where it came from.
struct StudiedRobot {
  std::string name;    ///< short name: "IPAnema_2", "cdpr4"
  std::string source;  ///< "CASPR examples/caspr/IPAnema_2_*.xml" or "preset"
  core::Robot robot;   ///< with joint none
  std::string refused; ///< why cdpr cannot model it ("": imported)
};

/// One pulley joint over a robot's RW_max.
struct JointIndices {
  core::Joint joint = core::Joint::kSR;
  /// The grid's nodes by status: converged (within every limit), over_tension and slack (an
  /// equilibrium near the desired pose, outside the tension limits), and the failures.
  studies::StatusCounts counts;
  std::size_t nodes = 0;  ///< grid nodes inside the frame
  std::size_t held = 0;   ///< nodes with an equilibrium: converged, over_tension or slack
  /// Mean ||p - p_des|| (m) and orientation error (rad) over the held nodes; NaN without any.
  double position_index = 0.0, orientation_index = 0.0;
  /// Each grid node's ||p - p_des||, m; NaN where the node is not held.
  std::vector<double> node_errors;
  /// Share of the nodes whose equilibrium is within every limit (converged), %.
  double within_limits_percent() const;
};

struct RobotRow {
  StudiedRobot studied;
  core::Controller controller = core::Controller::kStandard;
  bool fully_constrained = false;
  std::optional<core::AxisBox> rw_max;   ///< none: the standard model holds no node
  studies::StatusCounts rw_counts;       ///< the RW_max grid's nodes by status
  std::vector<JointIndices> joints;      ///< none, SR, DR (empty without RW_max)
  std::string diagnosis;                 ///< why a robot is infeasible as given, or ""
};

/// The robots: CASPR's spatial models found in settings.caspr_dir, then the presets.
/// @throws std::invalid_argument when the folder holds no CASPR model, naming it.
std::vector<StudiedRobot> studied_robots(const RobotsSettings& settings);

/// The controller that fits a robot: standard where it hangs below its pulleys, else pretensioned.
core::Controller fitting_controller(const core::Robot& robot);

std::vector<RobotRow> run_robots(const studies::StudyContext& ctx, const RobotsSettings& settings);

/// summary.json, robots.csv, report.md and the figure, into ctx.out_dir.
void write_robots(const studies::StudyContext& ctx, const std::vector<RobotRow>& rows, const RobotsSettings& settings,
                  double seconds);

}  // namespace cdpr::paper
