#pragma once
// The one equilibrium interface (docs/architecture.md). A model is built once from a robot and
// the model options; that is the one place that decides which equations hold the platform
// (the paper's three cables, every cable of a point mass, a rigid platform) and refuses a
// combination the model does not have. Consumers (points, paths, planes, plans, calibration,
// compensation, Python) hold a model and call `solve`; none of them picks a solver. The cable
// law (core/cable/cable_law.hpp) and the cable shape (straight or catenary, docs/sag.md) are the
// robot's and the options', applied by every kind's equations alike.
//
//   const core::EquilibriumModel model(robot, options);
//   const core::Equilibrium e = model.solve(core::Command{p_des});
//   if (e.feasible()) use(e.p, e.error, e.tensions);

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/equilibrium/equilibrium_sensitivity.hpp"
#include "core/robot/frame.hpp"
#include "core/three_cable/point_evaluation.hpp"

namespace cdpr::core {

struct Equilibrium;

/// What the controller commands at one desired pose.
struct Command {
  Command() = default;
  /// The standard lengths at p_des and the desired orientation (R_des, or the model's).
  explicit Command(const Vec3& p, std::optional<Mat3> R = std::nullopt) : p_des(p), R_des(std::move(R)) {}
  /// Given lengths of every cable (of `only` alone, for the three-cable model).
  Command(const Vec3& p, std::vector<double> commanded, std::optional<CableSet> only = std::nullopt)
      : p_des(p), lengths(std::move(commanded)), set(only) {}

  Vec3 p_des = Vec3::Zero();
  /// A rigid platform's desired orientation; none: the model's (ModelOptions::orientation).
  std::optional<Mat3> R_des;
  /// Every cable's commanded length, m (the unstretched length is each plus the cable's
  /// offset); empty: the controller's (ModelOptions::controller) at p_des and the desired
  /// orientation, the standard lengths by default.
  std::vector<double> lengths;
  /// The three-cable model only: pay out and solve this set alone (no choice among sets).
  std::optional<CableSet> set;
  /// The solves start from p_des + start_offset, so that a command whose equilibrium is p_des
  /// is found by the solver, not given to it.
  Vec3 start_offset = Vec3::Zero();
  /// A neighbour's equilibrium to start from (null: from p_des), for the standard controller's
  /// lengths and straight cables: the three-cable model's sets as evaluate_point_from says, a
  /// rigid platform as RigidStart says (core/rigid/rigid_equilibrium.hpp), the cold answer
  /// standing wherever the warm one is in doubt. Every cable of a point mass starts from p_des.
  const Equilibrium* warm = nullptr;
  /// warm's own neighbour, one step further on the same line: the start is extrapolated.
  const Equilibrium* warm_second = nullptr;
};

/// The unit of Equilibrium::residual.
enum class ResidualUnit {
  kMetre,   ///< the straight three-cable DEGM_E: max |L_TE - L0 (1 + ε(t))|
  kNewton,  ///< a force balance: every cable, catenaries, or a rigid platform's force
};

/// One command's equilibrium, whatever the model's kind.
struct Equilibrium {
  EquilibriumKind kind = EquilibriumKind::kThreeCables;
  SetStatus status = SetStatus::kNotConverged;  ///< kConverged is feasible
  Vec3 p_des = Vec3::Zero();
  Mat3 R_des = Mat3::Identity();
  Vec3 p = Vec3::Zero();           ///< the equilibrium (the platform's reference point), m
  Mat3 R = Mat3::Identity();       ///< its orientation (R_des for a point mass)
  double error = 0.0;              ///< ||p - p_des||, m (eq. 14)
  double orientation_error = 0.0;  ///< angle of R_des^T R, rad (0 for a point mass)
  /// Every cable's tension, N, in cable order: 0 for a slack cable; NaN for a cable outside
  /// the three-cable set (and for every cable where no set was solved).
  std::vector<double> tensions;
  std::vector<int> slack;          ///< 0-based numbers of the slack cables (every cable, rigid)
  std::vector<double> commanded;   ///< every cable's commanded length, m (NaN outside a set)
  double residual = 0.0;           ///< in residual_unit (rigid platforms: the force's, N)
  ResidualUnit residual_unit = ResidualUnit::kMetre;
  double moment_residual = 0.0;    ///< rigid platforms: ||M||, N m (0 otherwise)
  /// Rigid platforms: the stiffness's smallest eigenvalue (MODEL.md §9); NaN otherwise.
  double min_stiffness_eigenvalue = std::numeric_limits<double>::quiet_NaN();
  int iterations = 0;
  std::optional<CableSet> set;        ///< the three-cable model's chosen (or commanded) set
  std::vector<SetResult> candidates;  ///< the three-cable model's candidate sets, each solved
  bool feasible() const { return status == SetStatus::kConverged; }
};

/// A compensated command (docs/compensation.md): the lengths that put the platform at p_des
/// under the model, and the tensions planned there.
struct CompensatedCommand {
  Command command;               ///< lengths of every cable (NaN outside a set), and the set
  std::vector<double> standard;  ///< the standard lengths at p_des, m
  std::vector<double> planned;   ///< the tensions planned at p_des, N (NaN outside a set)
};

class EquilibriumModel {
 public:
  /// Validates the robot and the combination of the options with it, and decides the kind.
  /// @throws std::invalid_argument for an invalid robot, or a combination the model does not
  ///         have (naming it): catenaries with rigid cables, --tension-at desired or a
  ///         polynomial cable law; rigid cables where every cable holds the platform; a
  ///         desired orientation for a point-mass platform.
  EquilibriumModel(Robot robot, EvaluationOptions options);

  EquilibriumKind kind() const { return kind_; }
  const Robot& robot() const { return robot_; }
  const EvaluationOptions& options() const { return options_; }
  /// The desired orientation of every pose: the options' for a rigid platform, I otherwise.
  const Mat3& desired_rotation() const { return R_des_; }
  /// The standard lengths of every cable at p_des (and the desired orientation), m.
  std::vector<double> standard_lengths(const Vec3& p_des) const;
  /// The lengths the model's controller commands at (p_des, R_des) (MODEL.md §11): the standard
  /// ones, or the pretensioned ones; nothing where the pretensioned controller plans no tensions.
  std::optional<std::vector<double>> controller_lengths(const Vec3& p_des, const Mat3& R_des) const;
  /// The command's desired orientation: its own, or the model's.
  /// @throws std::invalid_argument for an orientation given to a point-mass platform.
  Mat3 desired_rotation(const Command& command) const;

  /// The equilibrium the command reaches.
  /// @throws std::invalid_argument when p_des is not finite or outside the frame, the lengths
  ///         are not one finite positive length per cable (per cable of the set), or as
  ///         desired_rotation(command).
  Equilibrium solve(const Command& command) const;
  /// The same into `out`, reusing its vectors' storage: a loop over many poses (the study
  /// engine) allocates nothing once they have grown. Every field of `out` is set anew.
  void solve(const Command& command, Equilibrium* out) const;

  /// The equations an equilibrium of `solve` satisfies (for its derivatives, calibration).
  EquilibriumEquations equations(const Equilibrium& at) const;

  /// How the equilibrium `at` moves with robot parameters of the registry (core/model/parameters.hpp,
  /// "pulleys[2].z", "cable.young_modulus", "cable.law_e2", ...): one column per parameter,
  /// rows p (m per unit) and, for a rigid platform, the rotation w of R exp([w]x) (rad per
  /// unit). By the implicit function theorem at the solved pose, with the equations' central
  /// differences in each parameter (a step of 1e-4 m, or 1e-4 of its value: of E for a zero
  /// modulus); the commanded
  /// lengths stay those of `at`. Nothing where the equations are singular there.
  /// @throws std::invalid_argument for an unknown name, a label or a model option.
  std::optional<Eigen::MatrixXd> pose_derivatives(const Equilibrium& at, const std::vector<std::string>& parameters) const;

  /// The compensated command at p_des (core/compensation/three_cable_compensation.hpp for three cables, the set whose
  /// smallest tension is largest; core/compensation/every_cable_compensation.hpp for every cable); nothing
  /// where no command holds the platform there.
  /// @throws std::invalid_argument for catenary cables (require_straight_compensation).
  std::optional<CompensatedCommand> compensate(const Vec3& p_des) const;

 private:
  // The paper's controller on the three-cable model (no lengths, set or offset given): the
  // study engine's every point.
  void solve_standard_three_cables(const Command& command, Equilibrium* out) const;
  // The equilibrium where the controller plans no tensions (status kNoTensions).
  Equilibrium without_tensions(const Command& command, const Mat3& R_des) const;

  Robot robot_;
  EvaluationOptions options_;
  Frame frame_;
  EquilibriumKind kind_ = EquilibriumKind::kThreeCables;
  Mat3 R_des_ = Mat3::Identity();
};

/// The index of the candidate a three-cable equilibrium reports (its set: the chosen one, or
/// the most telling failure), -1 without any.
int reported_candidate(const Equilibrium& equilibrium);

/// A three-cable equilibrium's candidates as the point they were chosen at (best: the chosen
/// set when it is feasible, else -1).
PointResult candidate_point(const Equilibrium& equilibrium);

/// The kind of equations that hold the platform of `robot` under `model`.
EquilibriumKind equilibrium_kind(const Robot& robot, const ModelOptions& model);

/// "three-cable", "every-cable", "rigid-platform".
std::string to_string(EquilibriumKind kind);

}  // namespace cdpr::core
