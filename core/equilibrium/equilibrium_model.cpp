#include "core/equilibrium/equilibrium_model.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "core/every_cable/every_cable_equilibrium.hpp"
#include "core/sag/catenary_balance.hpp"
#include "core/three_cable/catenary_set.hpp"
#include "core/compensation/three_cable_compensation.hpp"
#include "core/three_cable/degm_problem.hpp"
#include "core/model/parameters.hpp"
#include "core/compensation/every_cable_compensation.hpp"
#include "core/compensation/pretensioned_controller.hpp"
#include "core/rigid/rigid_equilibrium.hpp"
#include "core/rigid/rigid_problem.hpp"

namespace cdpr::core {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const Robot& validated(const Robot& robot) {
  validate(robot);
  return robot;
}

// Refuses before any work the combinations of options and robot the equations do not have.
void require_combination(const Robot& robot, const ModelOptions& model, EquilibriumKind kind) {
  if (model.cable_shape == CableShape::kCatenary) {
    require_catenary_options(model);
    require_linear_law_for_catenary(robot);
    if (!robot.vertical_axes()) {
      throw std::invalid_argument("catenary cables (--cable-model catenary) hang in vertical pulley planes: robot \"" +
                                  robot.name + "\" has a pulley whose swivel axis is not +z (MODEL.md §11)");
    }
  }
  if (kind != EquilibriumKind::kThreeCables && !model.elastic) {
    throw std::invalid_argument(fmt::format("the {} model needs elastic cables (not --rigid): with rigid cables the "
                                            "lengths over-determine the pose; use --cables best3 on a point-mass robot",
                                            to_string(kind)));
  }
  if (kind == EquilibriumKind::kThreeCables && model.controller == Controller::kPretensioned) {
    throw std::invalid_argument("--controller pretensioned plans every cable's tension, and the three-cable model holds the "
                                "platform by three of them: use --cables all (a point mass on every cable) or a rigid platform");
  }
  if (!robot.rigid_platform() && !model.orientation.isZero(0.0)) {
    throw std::invalid_argument("a desired orientation (--rpy) for a point-mass platform, which has none: give the "
                                "robot platform anchors (a rigid platform) or leave --rpy at 0,0,0");
  }
}

// What an equilibrium of every cable gives alike (EveryCableResult, RigidResult); its vectors moved.
template <typename Result>
Equilibrium from_every_cable(Result&& r, EquilibriumKind kind) {
  Equilibrium e;
  e.kind = kind;
  e.status = r.status;
  e.p_des = r.p_des;
  e.p = r.p;
  e.error = r.error;
  e.iterations = r.iterations;
  e.tensions = std::move(r.tensions);
  e.slack = std::move(r.slack);
  e.residual = r.force_residual;
  e.residual_unit = ResidualUnit::kNewton;
  return e;
}

// A second neighbour counts only two evenly spaced steps back on one line: the start is then
// extrapolated from the two.
const Equilibrium* evenly_spaced_second(const Command& command) {
  if (!command.warm || !command.warm_second) return nullptr;
  const Vec3 step = command.p_des - 2.0 * command.warm->p_des + command.warm_second->p_des;
  return step.norm() < 1e-9 ? command.warm_second : nullptr;
}

// Where a rigid platform's warm solve starts: the neighbour's offset from its desired pose
// (position, and orientation error) at this one; nothing without a feasible straight-cable
// neighbour of the same kind.
std::optional<RigidStart> rigid_start(const Command& command, const Mat3& R_des, const ModelOptions& model) {
  const auto usable = [](const Equilibrium* n) { return n && n->kind == EquilibriumKind::kRigidPlatform && n->feasible(); };
  if (model.cable_shape != CableShape::kStraight || !usable(command.warm)) return std::nullopt;
  const Equilibrium& warm = *command.warm;
  Vec3 offset = warm.p - warm.p_des;
  if (const Equilibrium* second = evenly_spaced_second(command); usable(second)) {
    offset += offset - (second->p - second->p_des);
  }
  // The reach grows with the neighbours' distance up to the grids' neighbours (0.25 m): farther
  // apart (the index lattices' points, up to 2 m) it would test nothing.
  const double apart = std::min((command.p_des - warm.p_des).norm(), kWarmReachDistance);
  return RigidStart{command.p_des + offset, R_des * warm.R_des.transpose() * warm.R, kWarmReach + apart};
}

Equilibrium from_rigid(RigidResult&& r) {
  Equilibrium e = from_every_cable(std::move(r), EquilibriumKind::kRigidPlatform);
  e.R_des = r.R_des;
  e.R = r.R;
  e.orientation_error = r.orientation_error;
  e.moment_residual = r.moment_residual;
  e.min_stiffness_eigenvalue = r.min_stiffness_eigenvalue;
  return e;
}

// One set's result as the equilibrium of the three-cable model (the set's cables only).
void set_from(const SetResult& s, bool catenary, Equilibrium* e) {
  e->status = s.status;
  e->p = s.p;
  e->error = s.error;
  e->iterations = s.iterations;
  e->residual = s.residual;
  e->residual_unit = catenary ? ResidualUnit::kNewton : ResidualUnit::kMetre;
  e->set = s.set;
  for (int k = 0; k < 3; ++k) e->tensions[static_cast<std::size_t>(s.set[k])] = s.tensions[k];
}

Equilibrium from_point(PointResult&& r, int cables, bool catenary) {
  Equilibrium e;
  e.kind = EquilibriumKind::kThreeCables;
  e.p_des = e.p = r.p_des;
  e.status = SetStatus::kInaccessible;  // no candidate set at all
  e.tensions.assign(static_cast<std::size_t>(cables), kNaN);
  const int reported = reported_candidate(r);
  e.candidates = std::move(r.candidates);
  if (reported >= 0) set_from(e.candidates[static_cast<std::size_t>(reported)], catenary, &e);
  return e;
}

// The commanded lengths of every cable: the command's (those of its set, for a set), or the
// standard ones at (p_des, R_des).
std::vector<double> commanded_lengths(const EquilibriumModel& model, const Command& command, const Mat3& R_des) {
  if (command.lengths.empty()) return core::standard_lengths(model.robot(), command.p_des, R_des);
  const int m = model.robot().cable_count();
  if (!command.set) {
    require_commanded_lengths(CommandedLengths{command.lengths, Vec3::Zero()}, m);
    return command.lengths;
  }
  std::vector<double> of_set(command.lengths.size(), 1.0);  // only the set's are paid out
  for (const int i : *command.set) {
    if (i < 0 || i >= m || command.lengths.size() != static_cast<std::size_t>(m)) {
      throw std::invalid_argument(fmt::format("a commanded set needs one length per cable ({}) and cables 1 to {}", m, m));
    }
    of_set[static_cast<std::size_t>(i)] = command.lengths[static_cast<std::size_t>(i)];
  }
  require_commanded_lengths(CommandedLengths{of_set, Vec3::Zero()}, m);
  return command.lengths;
}

// The three-cable model: one commanded set, or every candidate set and the best feasible one.
Equilibrium solve_three_cables(const EquilibriumModel& model, const Command& command, const std::vector<double>& lengths) {
  const Robot& robot = model.robot();
  const bool catenary = model.options().model.cable_shape == CableShape::kCatenary;
  if (!command.set) {
    if (command.lengths.empty() && command.start_offset.isZero(0.0)) {
      return from_point(evaluate_point(robot, command.p_des, model.options()), robot.cable_count(), catenary);
    }
    return from_point(evaluate_point_with_lengths(robot, command.p_des, lengths, model.options(), command.start_offset),
                      robot.cable_count(), catenary);
  }
  const CableSet& set = *command.set;
  const Vec3 L(lengths[static_cast<std::size_t>(set[0])], lengths[static_cast<std::size_t>(set[1])],
               lengths[static_cast<std::size_t>(set[2])]);
  const DegmProblem problem = make_degm_problem_with_lengths(robot, set, L, model.options().model);
  Equilibrium e;
  e.p_des = command.p_des;
  e.tensions.assign(static_cast<std::size_t>(robot.cable_count()), kNaN);
  e.candidates = {evaluate_problem(robot, problem, command.p_des, command.p_des + command.start_offset, model.options())};
  set_from(e.candidates.front(), catenary, &e);
  return e;
}

// 1e-4 m for a length; else 1e-4 of the value, or of cable 1's E for a modulus that is 0
// (a linear law's E2), or 1e-4 for another zero.
double derivative_step(const Robot& robot, const Parameter& p, double value) {
  if (p.entry().unit == "m") return 1e-4;
  if (value != 0.0) return 1e-4 * std::abs(value);
  return p.entry().unit == "Pa" ? 1e-4 * robot.young_modulus(0) : 1e-4;
}

}  // namespace

// Where the controller plans no tensions: nothing is commanded, the platform is not held.
Equilibrium EquilibriumModel::without_tensions(const Command& command, const Mat3& R_des) const {
  Equilibrium e;
  e.kind = kind_;
  e.status = SetStatus::kNoTensions;
  e.p_des = e.p = command.p_des;
  e.R_des = e.R = R_des;
  e.tensions.assign(static_cast<std::size_t>(robot_.cable_count()), kNaN);
  e.commanded.assign(static_cast<std::size_t>(robot_.cable_count()), kNaN);
  e.residual_unit = kind_ == EquilibriumKind::kThreeCables ? ResidualUnit::kMetre : ResidualUnit::kNewton;
  return e;
}

int reported_candidate(const Equilibrium& e) {
  for (std::size_t i = 0; i < e.candidates.size() && e.set; ++i) {
    if (e.candidates[i].set == *e.set) return static_cast<int>(i);
  }
  return -1;
}

PointResult candidate_point(const Equilibrium& e) {
  return PointResult{e.p_des, e.candidates, e.feasible() ? reported_candidate(e) : -1};
}

EquilibriumKind equilibrium_kind(const Robot& robot, const ModelOptions& model) {
  if (robot.rigid_platform()) return EquilibriumKind::kRigidPlatform;
  return model.cables == CableModel::kAll ? EquilibriumKind::kEveryCable : EquilibriumKind::kThreeCables;
}

std::string to_string(EquilibriumKind kind) {
  switch (kind) {
    case EquilibriumKind::kThreeCables: return "three-cable";
    case EquilibriumKind::kEveryCable: return "every-cable";
    case EquilibriumKind::kRigidPlatform: return "rigid-platform";
  }
  return "";  // not reached: the switch is exhaustive
}

EquilibriumModel::EquilibriumModel(Robot robot, EvaluationOptions options)
    : robot_(std::move(robot)), options_(std::move(options)), frame_(validated(robot_)) {
  kind_ = equilibrium_kind(robot_, options_.model);
  require_combination(robot_, options_.model, kind_);
  R_des_ = core::desired_rotation(robot_, options_.model);
}

std::vector<double> EquilibriumModel::standard_lengths(const Vec3& p_des) const {
  return core::standard_lengths(robot_, p_des, R_des_);
}

Mat3 EquilibriumModel::desired_rotation(const Command& command) const {
  if (!command.R_des) return R_des_;
  if (kind_ != EquilibriumKind::kRigidPlatform) {
    throw std::invalid_argument(fmt::format("a desired orientation for robot \"{}\", whose platform is a point mass", robot_.name));
  }
  return *command.R_des;
}

namespace {

// Every field of `e` to its default, its vectors emptied with their storage kept.
void reset_keeping_storage(Equilibrium* e) {
  std::vector<double> tensions = std::move(e->tensions), commanded = std::move(e->commanded);
  std::vector<int> slack = std::move(e->slack);
  std::vector<SetResult> candidates = std::move(e->candidates);
  *e = Equilibrium{};
  tensions.clear();
  commanded.clear();
  slack.clear();
  candidates.clear();
  e->tensions = std::move(tensions);
  e->commanded = std::move(commanded);
  e->slack = std::move(slack);
  e->candidates = std::move(candidates);
}

}  // namespace

void EquilibriumModel::solve_standard_three_cables(const Command& command, Equilibrium* e) const {
  const Vec3& p_des = command.p_des;
  PointResult point;
  point.candidates = std::move(e->candidates);
  // Straight cables only (catenaries start cold: their warm starts are not checked against
  // cold ones), and a second neighbour only two evenly spaced steps back on one line.
  const bool straight = options_.model.cable_shape == CableShape::kStraight;
  const auto neighbour = [&](const Equilibrium* n) {
    return straight && n && n->kind == EquilibriumKind::kThreeCables ? Neighbour{&n->candidates, n->p_des} : Neighbour{};
  };
  const Neighbour second = neighbour(evenly_spaced_second(command));
  if (const Neighbour warm = neighbour(command.warm); warm.candidates) {  // inside the frame: solve() checked it
    evaluate_point_from(robot_, p_des, options_, warm, second, &point);
  } else {
    evaluate_point(robot_, p_des, options_, &point);
  }
  const int reported = reported_candidate(point);
  reset_keeping_storage(e);
  e->p_des = e->p = p_des;
  e->status = SetStatus::kInaccessible;  // no candidate set at all
  const auto m = static_cast<std::size_t>(robot_.cable_count());
  e->tensions.assign(m, kNaN);
  e->candidates = std::move(point.candidates);
  const auto standard = [&](int i) { return standard_length(robot_, i, p_des, R_des_); };
  if (reported < 0) {  // every cable's standard length, as no set is chosen
    for (int i = 0; i < robot_.cable_count(); ++i) e->commanded.push_back(standard(i));
    return;
  }
  set_from(e->candidates[static_cast<std::size_t>(reported)], options_.model.cable_shape == CableShape::kCatenary, e);
  e->commanded.assign(m, kNaN);
  for (const int i : *e->set) e->commanded[static_cast<std::size_t>(i)] = standard(i);
}

std::optional<std::vector<double>> EquilibriumModel::controller_lengths(const Vec3& p_des, const Mat3& R_des) const {
  switch (options_.model.controller) {
    case Controller::kStandard: return core::standard_lengths(robot_, p_des, R_des);
    case Controller::kPretensioned: {
      PretensionedCommand c = pretensioned_command(robot_, p_des, R_des, options_.model);
      if (!c.holds()) return std::nullopt;
      return std::move(c.lengths);
    }
  }
  return std::nullopt;  // not reached: the switch is exhaustive
}

void EquilibriumModel::solve(const Command& command, Equilibrium* out) const {
  if (kind_ == EquilibriumKind::kThreeCables && options_.model.controller == Controller::kStandard && !command.set &&
      command.lengths.empty() && !command.R_des && command.start_offset.isZero(0.0)) {
    frame_.require(command.p_des);
    solve_standard_three_cables(command, out);
    return;
  }
  *out = solve(command);
}

Equilibrium EquilibriumModel::solve(const Command& command) const {
  frame_.require(command.p_des);
  const Mat3 R_des = desired_rotation(command);  // refuses an orientation for a point mass
  if (command.set && kind_ != EquilibriumKind::kThreeCables) {
    throw std::invalid_argument(fmt::format("a commanded three-cable set for the {} model, which holds the platform by "
                                            "every cable", to_string(kind_)));
  }
  if (command.lengths.empty() && options_.model.controller != Controller::kStandard) {
    std::optional<std::vector<double>> lengths = controller_lengths(command.p_des, R_des);
    if (!lengths) return without_tensions(command, R_des);
    Command planned = command;
    planned.lengths = std::move(*lengths);
    return solve(planned);
  }
  const std::vector<double> lengths = commanded_lengths(*this, command, R_des);
  const bool given = !command.lengths.empty() || !command.start_offset.isZero(0.0);
  const CommandedLengths commanded{lengths, command.start_offset};
  Equilibrium e;
  switch (kind_) {
    case EquilibriumKind::kThreeCables:
      e = solve_three_cables(*this, command, lengths);
      break;
    case EquilibriumKind::kEveryCable:
      e = from_every_cable(solve_every_cable(robot_, command.p_des, options_, EveryCableMethod::kForceBalance,
                                            given ? &commanded : nullptr),
                           kind_);
      e.R_des = e.R = R_des_;
      break;
    case EquilibriumKind::kRigidPlatform: {
      const std::optional<RigidStart> warm = given ? std::nullopt : rigid_start(command, R_des, options_.model);
      e = from_rigid(solve_rigid_platform(robot_, command.p_des, R_des, options_, RigidJacobian::kAnalytic,
                                          given ? &commanded : nullptr, warm ? &*warm : nullptr));
      break;
    }
  }
  e.commanded = lengths;
  if (e.set) {
    for (int i = 0; i < robot_.cable_count(); ++i) {
      const auto& s = *e.set;
      if (i != s[0] && i != s[1] && i != s[2]) e.commanded[static_cast<std::size_t>(i)] = kNaN;
    }
  }
  return e;
}

EquilibriumEquations EquilibriumModel::equations(const Equilibrium& at) const {
  EquilibriumEquations e{kind_, at.set.value_or(CableSet{}), at.commanded, at.p_des, at.R_des};
  for (std::size_t i = 0; i < e.commanded.size(); ++i) {
    if (std::isnan(e.commanded[i])) e.commanded[i] = 0.0;  // outside the set: not read
  }
  return e;
}

std::optional<Eigen::MatrixXd> EquilibriumModel::pose_derivatives(const Equilibrium& at,
                                                                 const std::vector<std::string>& parameters) const {
  std::vector<Parameter> resolved;
  std::vector<double> values, steps;
  for (const std::string& name : parameters) {
    resolved.emplace_back(name, robot_.cable_count());
    const Parameter& p = resolved.back();
    if (p.categorical() || p.entry().option()) {
      throw std::invalid_argument(fmt::format("pose derivatives take numeric robot parameters; {} is {}", name,
                                              p.categorical() ? "a choice among labels" : "a model option"));
    }
    values.push_back(p.value(robot_, options_));
    steps.push_back(derivative_step(robot_, p, values.back()));
  }
  const RobotVariation vary = [&](int j, double delta) {
    Robot moved = robot_;
    EvaluationOptions unused = options_;
    const auto k = static_cast<std::size_t>(j);
    resolved[k].apply(values[k] + delta, &moved, &unused);
    return moved;
  };
  Eigen::MatrixXd dx;
  if (!core::pose_derivatives(robot_, options_.model, equations(at), PlatformPose{at.p, at.R}, vary, steps, &dx)) {
    return std::nullopt;
  }
  return dx;
}

std::optional<CompensatedCommand> EquilibriumModel::compensate(const Vec3& p_des) const {
  require_straight_compensation(options_.model);
  frame_.require(p_des);
  const auto m = static_cast<std::size_t>(robot_.cable_count());
  CompensatedCommand out{Command(p_des), standard_lengths(p_des), {}};
  if (kind_ != EquilibriumKind::kThreeCables) {
    const EveryCableCommand c = compensate_every_cable(robot_, p_des, R_des_, options_.model);
    if (!c.holds()) return std::nullopt;
    out.command.lengths = c.compensated;
    out.planned.assign(c.distribution.tensions.data(), c.distribution.tensions.data() + c.distribution.tensions.size());
    return out;
  }
  const CompensationResult c = compensate_point(robot_, p_des, options_);
  if (!c.feasible()) return std::nullopt;
  const CompensatedSet& s = c.commands[static_cast<std::size_t>(c.chosen)];
  out.command.set = s.set;
  out.command.lengths.assign(m, kNaN);
  out.planned.assign(m, kNaN);
  for (int k = 0; k < 3; ++k) {
    out.command.lengths[static_cast<std::size_t>(s.set[k])] = s.compensated[k];
    out.planned[static_cast<std::size_t>(s.set[k])] = s.tensions[k];
  }
  return out;
}

}  // namespace cdpr::core
