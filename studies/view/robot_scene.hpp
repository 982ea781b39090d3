#pragma once
// What `cdpr view` draws (docs/view.md): the frame, each pulley with its swivel axis and lever
// arm, the winches, the cables at an equilibrium (their path over the sheave, tension, slack),
// the platform at its desired and its reached pose, boxes (RW_max, RW_C), and a study's error
// field (its CSV rows, each a node from p_des to the reached pose). Typed here; the page and
// its JSON are written by studies/output/view_output.*.

#include <optional>
#include <string>
#include <vector>

#include "core/equilibrium/equilibrium_model.hpp"
#include "studies/numeric_csv.hpp"

namespace cdpr::studies {

struct ScenePulley {
  core::Vec3 A = core::Vec3::Zero(), axis = core::Vec3::UnitZ();
  std::optional<core::Vec3> sheave_centre;  ///< H at the drawn pose (none for joint none)
  double radius = 0.0;
};

struct SceneCable {
  std::vector<core::Vec3> path;  ///< C, K, the wrap over the sheave, D, B
  double tension = 0.0;          ///< N; NaN outside the three-cable set
  bool slack = false;
};

struct SceneBox {
  std::string name;
  core::AxisBox box;
};

/// A study's CSV of nodes (x_des, y_des, z_des, x, y, z, error, ...), every field as written.
struct SceneField {
  std::string source;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::size_t rows_in_file = 0;  ///< before decimation (rows is every k-th when too many)
};

struct RobotScene {
  std::string robot;
  double max_tension = 0.0;  ///< T_a, N: the colour scale of the tensions
  core::Vec3 frame_min = core::Vec3::Zero(), frame_max = core::Vec3::Zero();
  std::vector<ScenePulley> pulleys;
  std::vector<core::Vec3> winches;
  std::vector<SceneCable> cables;
  core::Equilibrium equilibrium;       ///< the drawn pose
  std::vector<core::Vec3> anchors;     ///< B_i at the reached pose (the point itself for a point mass)
  std::vector<SceneBox> boxes;
  std::optional<SceneField> field;
};

/// Largest number of field rows a page carries; beyond, every k-th row is kept (and the page says so).
constexpr std::size_t kMaxViewRows = 40000;

/// The robot at the equilibrium of the command at p_des (R_des for a rigid platform).
/// @throws std::invalid_argument as EquilibriumModel (an invalid robot, p_des outside the frame).
RobotScene robot_scene(const core::EquilibriumModel& model, const core::Vec3& p_des, const std::optional<core::Mat3>& R_des);

/// The field of a study's node CSV (columns x_des, y_des, z_des, x, y, z and error at least).
/// @throws std::invalid_argument naming the file and the missing column.
SceneField read_scene_field(const std::string& csv);

}  // namespace cdpr::studies
