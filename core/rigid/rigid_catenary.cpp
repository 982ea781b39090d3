#include "core/rigid/rigid_catenary.hpp"

#include <Eigen/Eigenvalues>
#include <limits>

#include "core/rigid/rigid_straight.hpp"
#include "core/robot/frame.hpp"
#include "core/math/residual_levenberg_marquardt.hpp"

namespace cdpr::core {

bool catenary_wrench(const CatenaryBalance& balance, const Vec3& p, const Mat3& R, Vec6* residual, Mat6* jacobian,
                     std::vector<CatenaryPull>* pulls) {
  const Robot& robot = *balance.robot;
  const Vec3 weight = balance.w_ext;
  Vec3 force = weight;
  Vec3 moment = (R * robot.center_of_mass).cross(weight);
  Mat6 J = Mat6::Zero();
  if (pulls != nullptr) pulls->clear();
  for (std::size_t k = 0; k < balance.cables.size(); ++k) {
    const int i = balance.cables[k];
    const Vec3 arm = R * robot.anchor(i);
    CatenaryPull pull = catenary_pull(balance, static_cast<int>(k), p + arm);
    if (!pull.valid) return false;
    if (!pull.slack) {
      const Vec3& f = pull.cable.force_on_platform;
      force += f;
      moment += arm.cross(f);
      add_cable_jacobian(-pull.cable.force_jacobian, R, robot.anchor(i), R.transpose() * f, &J);
    }
    if (pulls != nullptr) pulls->push_back(std::move(pull));
  }
  J.block<3, 3>(3, 3) += skew(robot.center_of_mass) * skew(R.transpose() * weight);
  if (jacobian != nullptr) *jacobian = J;
  residual->head<3>() = force;
  residual->tail<3>() = R.transpose() * moment;
  return true;
}

namespace {

// The wrench at R = R_k exp([w]x): the Jacobian about R times the right Jacobian of exp,
// kept for TinySolver's second call at an accepted step.
struct CatenaryWrench {
  using Scalar = double;
  enum { NUM_RESIDUALS = 6, NUM_PARAMETERS = 6 };
  const CatenaryBalance* balance;
  Mat3 R_k;
  mutable LastEvaluation<6> last;  // a cache: TinySolver calls the function as const

  bool operator()(const double* x, double* residual, double* jacobian) const {
    if (!last.holds(x)) {
      const Vec3 w(x[3], x[4], x[5]);
      last.x = Eigen::Map<const Vec6>(x);
      last.stored = true;
      last.valid = catenary_wrench(*balance, Vec3(x[0], x[1], x[2]), R_k * rotation_exp(w), &last.residual, &last.jacobian);
      if (last.valid) last.jacobian.rightCols<3>() = last.jacobian.rightCols<3>() * right_jacobian(w);
    }
    if (!last.valid) {
      reject_step<6>(residual, jacobian);
      return false;
    }
    Eigen::Map<Vec6>{residual} = last.residual;
    if (jacobian != nullptr) Eigen::Map<Mat6>{jacobian} = last.jacobian;
    return true;
  }
};

struct CatenaryPose {
  bool valid = false;
  Vec3 p = Vec3::Zero();
  Mat3 R = Mat3::Identity();
  Vec6 wrench = Vec6::Zero();
  Mat6 jacobian = Mat6::Zero();
  std::vector<CatenaryPull> pulls;
  int iterations = 0;
  double residual() const {
    return valid ? std::max(wrench.head<3>().norm(), wrench.tail<3>().norm()) : std::numeric_limits<double>::infinity();
  }
};

// Rounds of LM from (p, R), each folding the rotation found into R, until the residual is
// below the tolerance or stops falling.
CatenaryPose solve_from(const CatenaryBalance& balance, double tolerance, const Vec3& start, const Mat3& R_start,
                        int max_iterations) {
  CatenaryPose s;
  s.p = start;
  s.R = R_start;
  double last = std::numeric_limits<double>::infinity();
  for (int round = 0; round < 3; ++round) {
    CatenaryWrench function{&balance, s.R, {}};
    Vec6 x;
    x << s.p, Vec3::Zero();
    // Done once |F|^2 + |M|^2 <= (tolerance / 2)^2, as the straight model's rounds.
    // Damping 1e-6, as the point mass's catenary balance: the start is the straight equilibrium.
    s.iterations += residual_levenberg_marquardt(function, max_iterations, &x, 0.125 * tolerance * tolerance, 1e6);
    s.p = x.head<3>();
    s.R = s.R * rotation_exp(x.tail<3>());
    s.valid = catenary_wrench(balance, s.p, s.R, &s.wrench, &s.jacobian, &s.pulls);
    if (!s.valid || s.residual() <= tolerance || !(s.residual() < last)) break;
    last = s.residual();
  }
  return s;
}

void classify(const Robot& robot, const Frame& frame, const ModelOptions& model, double tolerance, const CatenaryPose& s,
              RigidResult* result) {
  set_rigid_pose(s.p, s.R, s.wrench, s.valid, s.iterations, result);
  if (s.valid) {
    for (std::size_t i = 0; i < s.pulls.size(); ++i) {
      result->tensions.push_back(largest_tension(s.pulls[i]));
      if (s.pulls[i].slack) result->slack.push_back(static_cast<int>(i));
    }
    result->min_stiffness_eigenvalue = smallest_stiffness_eigenvalue(robot, s.jacobian);
  }
  result->status = rigid_status(robot, frame, model, s.valid, s.residual(), tolerance, *result);
}

}  // namespace

RigidResult solve_rigid_catenary(const Robot& robot, const Frame& frame, const RigidProblem& problem, const Vec3& p_des,
                                 const Mat3& R_des, const EvaluationOptions& options, const CommandedLengths* commanded) {
  require_catenary_options(options.model);
  const CatenaryBalance balance = make_catenary_balance(robot, cable_indices(robot), problem.L0, problem.exact_dr);
  const RigidResult first =
      solve_straight_rigid(frame, problem, p_des, R_des, options, RigidJacobian::kAnalytic, commanded);
  CatenaryPose best;
  for (const auto& [p, R] : {std::pair{first.p, first.R}, std::pair{p_des, R_des}}) {
    CatenaryPose trial = solve_from(balance, problem.wrench_tolerance, p, R, options.solver.max_iterations);
    if (trial.residual() < best.residual()) best = std::move(trial);
    if (best.residual() <= problem.wrench_tolerance) break;
  }
  RigidResult result;
  result.p_des = p_des;
  result.R_des = R_des;
  classify(robot, frame, options.model, problem.wrench_tolerance, best, &result);
  return result;
}

}  // namespace cdpr::core
