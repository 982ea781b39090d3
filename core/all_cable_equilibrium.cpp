#include "core/all_cable_equilibrium.hpp"

#include <ceres/tiny_solver.h>
#include <ceres/tiny_solver_autodiff_function.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "core/cable_geometry.hpp"
#include "core/frame.hpp"

namespace cdpr::core {

namespace {

// Everything constant while solving one p_des.
struct AllCableProblem {
  const Robot* robot = nullptr;
  bool exact_dr = false;
  std::vector<double> L0;         ///< unstretched lengths, m
  std::vector<double> stiffness;  ///< E_i S / L0_i, N/m
  Vec3 w_ext = Vec3::Zero();
};

// The force balance sum_i t_i u_Ei - w_ext, N (TinySolver functor, double or Jet).
struct ForceBalance {
  enum { NUM_RESIDUALS = 3, NUM_PARAMETERS = 3 };
  const AllCableProblem* problem;
  static constexpr double kInvalidResidual = 1e7;  // N: a step into broken geometry is rejected

  template <typename T>
  bool operator()(const T* x, T* residual) const {
    const Robot& robot = *problem->robot;
    const Vec3T<T> p(x[0], x[1], x[2]);
    Vec3T<T> force = -problem->w_ext.cast<T>();
    for (int i = 0; i < robot.cable_count(); ++i) {
      const CableGeometry<T> g = cable_geometry<T, GeometryOutputs::kLengths>(
          robot.pulleys[static_cast<std::size_t>(i)], robot.winches[static_cast<std::size_t>(i)], robot.pulley, p,
          problem->exact_dr);
      if (!g.valid()) {
        for (int k = 0; k < 3; ++k) residual[k] = T(kInvalidResidual);
        return false;
      }
      const T stretch = g.L_TE - T(problem->L0[static_cast<std::size_t>(i)]);
      if (stretch > T(0.0)) force += (T(problem->stiffness[static_cast<std::size_t>(i)]) * stretch) * g.u_E;
    }
    for (int k = 0; k < 3; ++k) residual[k] = force[k];
    return true;
  }
};

AllCableProblem make_problem(const Robot& robot, const Vec3& p_des, const EvaluationOptions& options) {
  AllCableProblem problem;
  problem.robot = &robot;
  problem.exact_dr = options.model.exact_dr;
  problem.w_ext = Vec3(0.0, 0.0, -robot.platform_mass * robot.gravity);
  for (int i = 0; i < robot.cable_count(); ++i) {
    const double L0 = standard_length<double>(robot.pulleys[static_cast<std::size_t>(i)],
                                              robot.winches[static_cast<std::size_t>(i)], p_des);
    problem.L0.push_back(L0);
    problem.stiffness.push_back(robot.axial_stiffness(i) / L0);
  }
  return problem;
}

// Cables whose path at p is longer than their unstretched length (NaN geometry: none).
int taut_cables(const AllCableProblem& problem, const Vec3& p) {
  const Robot& robot = *problem.robot;
  int taut = 0;
  for (int i = 0; i < robot.cable_count(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const CableGeometry<double> g =
        cable_geometry<double, GeometryOutputs::kLengths>(robot.pulleys[k], robot.winches[k], robot.pulley, p, problem.exact_dr);
    if (!g.valid()) return 0;
    taut += g.L_TE > problem.L0[k];
  }
  return taut;
}

// Where the solve starts: p_des, or, when too few cables are taut there for the force
// balance to have a Jacobian of full rank (with pulleys a cable's path at p_des can be
// shorter than the standard length), the first pose straight below p_des with three taut
// cables (or the first with one), dropping by doubling steps from 0.1 mm.
Vec3 starting_pose(const AllCableProblem& problem, const Vec3& p_des) {
  const int wanted = std::min(3, problem.robot->cable_count());
  if (taut_cables(problem, p_des) >= wanted) return p_des;
  std::optional<Vec3> first_taut;
  double drop = 1e-4;
  for (int k = 0; k < 20 && p_des.z() - drop >= problem.robot->winches.front().z(); ++k, drop *= 2.0) {
    const Vec3 p = p_des - Vec3(0.0, 0.0, drop);
    const int taut = taut_cables(problem, p);
    if (taut >= wanted) return p;
    if (taut > 0 && !first_taut) first_taut = p;
  }
  return first_taut.value_or(p_des);
}

struct Solve {
  Vec3 p;
  double residual = 0.0;
  int iterations = 0;
  bool valid = false;
};

Solve solve_from(const AllCableProblem& problem, const Vec3& start, int max_iterations) {
  using AutoDiff = ceres::TinySolverAutoDiffFunction<ForceBalance, 3, 3>;
  ForceBalance functor{&problem};
  AutoDiff function(functor);
  ceres::TinySolver<AutoDiff> solver;
  solver.options.max_num_iterations = max_iterations;
  solver.options.gradient_tolerance = 0.0;
  solver.options.parameter_tolerance = 1e-15;
  solver.options.function_tolerance = 0.0;
  Eigen::Vector3d x = start;
  const auto summary = solver.Solve(function, &x);
  Solve out;
  out.p = x;
  out.iterations = summary.iterations;
  Vec3 r;
  out.valid = functor(x.data(), r.data());
  out.residual = out.valid ? r.norm() : std::numeric_limits<double>::infinity();
  return out;
}

void classify(const Robot& robot, const Frame& frame, const AllCableProblem& problem, const Solve& s,
              AllCableResult* result) {
  result->p = s.p;
  result->error = (s.p - result->p_des).norm();
  result->force_residual = s.residual;
  result->iterations = s.iterations;
  if (!s.valid) {
    result->status = SetStatus::kInaccessible;
    return;
  }
  for (int i = 0; i < robot.cable_count(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const CableGeometry<double> g =
        cable_geometry<double, GeometryOutputs::kLengths>(robot.pulleys[k], robot.winches[k], robot.pulley, s.p, problem.exact_dr);
    const double t = problem.stiffness[k] * std::max(0.0, g.L_TE - problem.L0[k]);
    result->tensions.push_back(t);
    if (t <= 0.0) result->slack.push_back(i);
  }
  bool below = true;
  for (const Vec3& a : robot.pulleys) below = below && s.p.z() < a.z();
  if (!below || !frame.contains(s.p)) result->status = SetStatus::kInaccessible;  // above a pulley, or through the floor
  else if (s.residual > kForceTolerance) result->status = SetStatus::kNotConverged;
  else if (*std::max_element(result->tensions.begin(), result->tensions.end()) > robot.cable.max_tension) {
    result->status = SetStatus::kOverTension;
  } else {
    result->status = SetStatus::kConverged;
  }
}

}  // namespace

AllCableResult solve_all_cables(const Robot& robot, const Vec3& p_des, const EvaluationOptions& options) {
  if (!options.model.elastic) {
    throw std::invalid_argument("the all-cable model needs elastic cables: with rigid cables the commanded lengths "
                                "over-determine the pose (use --cables best3 with --rigid)");
  }
  const Frame frame(robot);  // built once per pose: the hull is the costly part
  frame.require(p_des);
  const AllCableProblem problem = make_problem(robot, p_des, options);
  AllCableResult result;
  result.p_des = p_des;
  // Starts, in order, until one converges: each three-cable set's DEGM_E equilibrium (the
  // all-cable one where the other cables are slack, and close to it elsewhere), then p_des
  // or the first pose below it with three taut cables, then lower by one cable's stretch
  // under the whole weight. The best residual is kept.
  std::vector<Vec3> starts;
  EvaluationOptions sets = options;
  sets.model.strict = false;
  sets.model.tension_check = TensionCheck::kSolvedPose;
  for (const SetResult& c : evaluate_point(robot, p_des, sets).candidates) {
    if (c.status == SetStatus::kConverged || c.status == SetStatus::kOverTension) starts.push_back(c.p);
  }
  const Vec3 below = starting_pose(problem, p_des);
  double largest = 0.0;
  for (double k : problem.stiffness) largest = std::max(largest, -problem.w_ext.z() / k);
  starts.push_back(below);
  starts.push_back(below - Vec3(0.0, 0.0, largest));
  Solve s;
  s.residual = std::numeric_limits<double>::infinity();
  for (const Vec3& start : starts) {
    const Solve trial = solve_from(problem, start, options.solver.max_iterations);
    if (trial.valid && trial.residual < s.residual) s = trial;
    if (s.residual <= kForceTolerance) break;
  }
  if (!std::isfinite(s.residual)) s = solve_from(problem, p_des, options.solver.max_iterations);
  classify(robot, frame, problem, s, &result);
  return result;
}

}  // namespace cdpr::core
