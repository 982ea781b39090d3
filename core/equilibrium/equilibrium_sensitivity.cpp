#include "core/equilibrium/equilibrium_sensitivity.hpp"

#include <Eigen/LU>
#include <cmath>

#include "core/every_cable/every_cable_equilibrium.hpp"
#include "core/every_cable/every_cable_problem.hpp"
#include "core/sag/catenary_balance.hpp"
#include "core/model/commanded_lengths.hpp"
#include "core/three_cable/degm_problem.hpp"
#include "core/rigid/rigid_catenary.hpp"
#include "core/rigid/rigid_problem.hpp"
#include "core/math/rotation.hpp"
#include "core/math/scalar.hpp"

namespace cdpr::core {

namespace {

template <int N>
using JetN = ceres::Jet<double, N>;

// The residual's values and derivatives out of Jets.
template <int N, typename Vector>
void unpack(const Vector& jets, Eigen::VectorXd* F, Eigen::MatrixXd* F_x) {
  F->resize(jets.size());
  if (F_x) F_x->resize(jets.size(), N);
  for (int k = 0; k < jets.size(); ++k) {
    (*F)[k] = jets[k].a;
    if (F_x) F_x->row(k) = jets[k].v.transpose();
  }
}

bool three_cable_residual(const Robot& robot, const ModelOptions& model, const EquilibriumEquations& e, const Vec3& p,
                          Eigen::VectorXd* F, Eigen::MatrixXd* F_x) {
  Vec3 commanded;
  for (int k = 0; k < 3; ++k) commanded[k] = e.commanded[static_cast<std::size_t>(e.set[static_cast<std::size_t>(k)])];
  const DegmProblem problem = make_degm_problem_with_lengths(robot, e.set, commanded, model);
  Vec3T<JetN<3>> x;
  for (int k = 0; k < 3; ++k) x[k] = JetN<3>(p[k], k);
  const DegmState<JetN<3>> state = evaluate_degm<JetN<3>>(problem, x);
  if (!state.valid) return false;
  unpack<3>(state.residual, F, F_x);
  return true;
}

bool every_cable_residual(const Robot& robot, const ModelOptions& model, const EquilibriumEquations& e, const Vec3& p,
                          Eigen::VectorXd* F, Eigen::MatrixXd* F_x) {
  EveryCableProblem problem = make_every_cable_problem(robot, e.p_des, model.exact_dr);
  use_commanded_lengths(robot, CommandedLengths{e.commanded, Vec3::Zero()}, &problem);
  Vec3T<JetN<3>> x, force;
  for (int k = 0; k < 3; ++k) x[k] = JetN<3>(p[k], k);
  if (!force_balance<JetN<3>>(problem, x, &force)) return false;
  unpack<3>(force, F, F_x);
  return true;
}

bool rigid_residual(const Robot& robot, const ModelOptions& model, const EquilibriumEquations& e, const PlatformPose& pose,
                    Eigen::VectorXd* F, Eigen::MatrixXd* F_x) {
  RigidProblem problem = make_rigid_problem(robot, e.p_des, e.R_des, model.exact_dr);
  use_commanded_lengths(robot, CommandedLengths{e.commanded, Vec3::Zero()}, &problem);
  Vec3T<JetN<6>> p, w;
  for (int k = 0; k < 3; ++k) {
    p[k] = JetN<6>(pose.p[k], k);
    w[k] = JetN<6>(0.0, k + 3);
  }
  Vec6T<JetN<6>> wrench;
  if (!platform_wrench<JetN<6>>(problem, p, pose.R, w, &wrench)) return false;
  unpack<6>(wrench, F, F_x);
  return true;
}

// The unstretched lengths the equations command (commanded + offset), for `cables`.
std::vector<double> unstretched(const Robot& robot, const EquilibriumEquations& e, const std::vector<int>& cables) {
  std::vector<double> L0;
  for (int i : cables) L0.push_back(e.commanded[static_cast<std::size_t>(i)] + robot.length_offset(i));
  return L0;
}

// The catenaries' force balance on a point mass (docs/sag.md), N, for the set or every cable.
bool catenary_point_residual(const Robot& robot, const ModelOptions& model, const EquilibriumEquations& e, const Vec3& p,
                             Eigen::VectorXd* F, Eigen::MatrixXd* F_x) {
  const std::vector<int> cables =
      e.kind == EquilibriumKind::kThreeCables ? std::vector<int>(e.set.begin(), e.set.end()) : cable_indices(robot);
  const CatenaryBalance balance = make_catenary_balance(robot, cables, unstretched(robot, e, cables), model.exact_dr);
  Vec3 residual;
  Mat3 jacobian;
  if (!catenary_force_balance(balance, p, &residual, &jacobian)) return false;
  *F = residual;
  if (F_x) *F_x = jacobian;
  return true;
}

// The catenaries' wrench [F; R^T M] on a rigid platform, N and N m.
bool catenary_rigid_residual(const Robot& robot, const ModelOptions& model, const EquilibriumEquations& e,
                             const PlatformPose& pose, Eigen::VectorXd* F, Eigen::MatrixXd* F_x) {
  const std::vector<int> cables = cable_indices(robot);
  const CatenaryBalance balance = make_catenary_balance(robot, cables, unstretched(robot, e, cables), model.exact_dr);
  Vec6 wrench;
  Mat6 jacobian;
  if (!catenary_wrench(balance, pose.p, pose.R, &wrench, &jacobian)) return false;
  *F = wrench;
  if (F_x) *F_x = jacobian;
  return true;
}

// The pose moved by dx: p + dx_p, R exp([dx_w]x).
PlatformPose moved(const PlatformPose& pose, const Eigen::VectorXd& dx) {
  PlatformPose out{pose.p + dx.head<3>(), pose.R};
  if (dx.size() == 6) out.R = pose.R * rotation_exp(Vec3(dx.tail<3>()));
  return out;
}

}  // namespace

bool equilibrium_residual(const Robot& robot, const ModelOptions& model, const EquilibriumEquations& equations,
                          const PlatformPose& pose, Eigen::VectorXd* F, Eigen::MatrixXd* F_x) {
  if (model.cable_shape == CableShape::kCatenary) {
    if (equations.kind == EquilibriumKind::kRigidPlatform) return catenary_rigid_residual(robot, model, equations, pose, F, F_x);
    return catenary_point_residual(robot, model, equations, pose.p, F, F_x);
  }
  switch (equations.kind) {
    case EquilibriumKind::kThreeCables:
      return three_cable_residual(robot, model, equations, pose.p, F, F_x);
    case EquilibriumKind::kEveryCable:
      return every_cable_residual(robot, model, equations, pose.p, F, F_x);
    case EquilibriumKind::kRigidPlatform:
      return rigid_residual(robot, model, equations, pose, F, F_x);
  }
  return false;
}

double equilibrium_tolerance(const Robot& robot, const EvaluationOptions& options, const EquilibriumEquations& equations) {
  switch (equations.kind) {
    case EquilibriumKind::kThreeCables:
      // The catenaries' balance is in N (core/three_cable/catenary_set.hpp), the straight DEGM_E in m.
      return options.model.cable_shape == CableShape::kCatenary ? kForceTolerance : options.solver.residual_tolerance;
    case EquilibriumKind::kEveryCable:
      return kForceTolerance;
    case EquilibriumKind::kRigidPlatform:
      return std::max(kWrenchTolerance, make_rigid_problem(robot, equations.p_des, equations.R_des, false).wrench_tolerance);
  }
  return 0.0;
}

bool newton_equilibrium(const Robot& robot, const EvaluationOptions& options, const EquilibriumEquations& equations,
                        PlatformPose* pose) {
  constexpr int kIterations = 30, kHalvings = 12;
  constexpr double kRoundOffStep = 1e-13;  // m or rad: a step of this size changes nothing a tracker measures
  Eigen::VectorXd F, F_trial;
  Eigen::MatrixXd F_x;
  if (!equilibrium_residual(robot, options.model, equations, *pose, &F, &F_x)) return false;
  const double tolerance = equilibrium_tolerance(robot, options, equations);
  for (int iteration = 0; iteration < kIterations; ++iteration) {
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(F_x);
    Eigen::VectorXd step = -lu.solve(F);
    if (!step.allFinite()) return false;
    bool improved = false;
    for (int h = 0; h < kHalvings && !improved; ++h, step *= 0.5) {
      const PlatformPose trial = moved(*pose, step);
      if (equilibrium_residual(robot, options.model, equations, trial, &F_trial, nullptr) &&
          F_trial.norm() < F.norm()) {
        *pose = trial;
        improved = true;
      }
    }
    if (!improved || step.norm() < kRoundOffStep) break;
    if (!equilibrium_residual(robot, options.model, equations, *pose, &F, &F_x)) return false;
  }
  equilibrium_residual(robot, options.model, equations, *pose, &F, nullptr);
  return F.lpNorm<Eigen::Infinity>() <= tolerance;
}

bool pose_derivatives(const Robot& robot, const ModelOptions& model, const EquilibriumEquations& equations,
                      const PlatformPose& pose, const RobotVariation& vary, const std::vector<double>& steps,
                      Eigen::MatrixXd* dx) {
  Eigen::VectorXd F, F_plus, F_minus;
  Eigen::MatrixXd F_x;
  if (!equilibrium_residual(robot, model, equations, pose, &F, &F_x)) return false;
  Eigen::MatrixXd F_theta(F.size(), static_cast<Eigen::Index>(steps.size()));
  const auto central = [&](int parameter, double h, Eigen::VectorXd* D) {
    if (!equilibrium_residual(vary(parameter, h), model, equations, pose, &F_plus, nullptr) ||
        !equilibrium_residual(vary(parameter, -h), model, equations, pose, &F_minus, nullptr)) {
      return false;
    }
    *D = (F_plus - F_minus) / (2.0 * h);
    return true;
  };
  // A catenary's pull bends with its unstretched length far more than a straight cable's (at
  // a step of 1e-4 m its central difference is 1e-4 off): extrapolated from h and h/2 there.
  const bool extrapolate = model.cable_shape == CableShape::kCatenary;
  Eigen::VectorXd D, D_half;
  for (std::size_t j = 0; j < steps.size(); ++j) {
    const int parameter = static_cast<int>(j);
    if (!central(parameter, steps[j], &D)) return false;
    if (extrapolate) {
      if (!central(parameter, 0.5 * steps[j], &D_half)) return false;
      D = (4.0 * D_half - D) / 3.0;
    }
    F_theta.col(static_cast<Eigen::Index>(j)) = D;
  }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(F_x);
  if (!lu.isInvertible()) return false;
  *dx = -lu.solve(F_theta);
  return dx->allFinite();
}

}  // namespace cdpr::core
