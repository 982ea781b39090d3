#include "core/sag/catenary_balance.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/cable/cable_geometry.hpp"
#include "core/cable/cable_law.hpp"
#include "core/math/residual_levenberg_marquardt.hpp"

namespace cdpr::core {

void require_linear_law_for_catenary(const Robot& robot) {
  if (!robot.cable.polynomial_law()) return;
  throw std::invalid_argument(fmt::format(
      "--cable-model catenary with the {} cable law is not available: the elastic catenary's closed form holds for "
      "the linear law; use --cable-model straight, or cable.law_e2 = cable.law_e3 = 0",
      describe_cable_law(robot)));
}

CatenaryBalance make_catenary_balance(const Robot& robot, std::vector<int> cables, std::vector<double> L0, bool exact_dr) {
  const double mass = robot.cable.linear_mass;
  if (!std::isfinite(mass) || mass < 0.0) {
    throw std::invalid_argument(fmt::format("cable.linear_mass = {} kg/m must be finite and >= 0", mass));
  }
  require_linear_law_for_catenary(robot);
  if (!robot.vertical_axes()) {
    throw std::invalid_argument("catenary cables hang in vertical pulley planes: robot \"" + robot.name +
                                "\" has a pulley whose swivel axis is not +z (MODEL.md §11)");
  }
  CatenaryBalance balance;
  balance.robot = &robot;
  balance.weight_per_length = robot.cable_weight_per_length();
  balance.w_ext = robot.external_force();
  balance.exact_dr = exact_dr;
  balance.warm.assign(cables.size(), SaggingCable{});
  balance.cables = std::move(cables);
  balance.L0 = std::move(L0);
  return balance;
}

namespace {

// Whether the straight path at P is no longer than the unstretched length (a slack cable).
bool straight_slack(const CatenaryBalance& balance, int i, double L0, const Vec3& P) {
  const Robot& robot = *balance.robot;
  const CableGeometry<double> g = cable_geometry<double, GeometryOutputs::kLengths>(robot.mount(i), robot.pulley_of(i), P,
                                                                                     balance.exact_dr);
  return g.valid() && g.L_TE <= L0;
}

}  // namespace

CatenaryPull catenary_pull(const CatenaryBalance& balance, int k, const Vec3& P) {
  const auto j = static_cast<std::size_t>(k);
  const int i = balance.cables[j];
  CatenaryPull pull;
  if (balance.weight_per_length == 0.0 && straight_slack(balance, i, balance.L0[j], P)) {
    pull.valid = pull.slack = true;  // a weightless cable longer than its path holds nothing
    return pull;
  }
  pull.cable = sagging_cable(*balance.robot, i, P, balance.L0[j], balance.weight_per_length, &balance.warm[j],
                             balance.exact_dr);
  if (pull.cable.status == CatenaryStatus::kConverged) {
    pull.valid = true;
    balance.warm[j] = pull.cable;
    return pull;
  }
  pull.valid = pull.slack = straight_slack(balance, i, balance.L0[j], P);
  return pull;
}

bool catenary_force_balance(const CatenaryBalance& balance, const Vec3& p, Vec3* residual, Mat3* jacobian,
                            std::vector<CatenaryPull>* pulls) {
  Vec3 r = -balance.w_ext;
  Mat3 J = Mat3::Zero();
  if (pulls != nullptr) pulls->clear();
  for (std::size_t k = 0; k < balance.cables.size(); ++k) {
    CatenaryPull pull = catenary_pull(balance, static_cast<int>(k), p);
    if (!pull.valid) return false;
    if (!pull.slack) {
      r -= pull.cable.force_on_platform;
      J -= pull.cable.force_jacobian;
    }
    if (pulls != nullptr) pulls->push_back(std::move(pull));
  }
  *residual = r;
  if (jacobian != nullptr) *jacobian = J;
  return true;
}

namespace {

// The balance with its Jacobian (TinySolver function; column-major J), the last evaluation
// kept (each is a catenary per cable), with its cables' pulls.
struct CatenaryFunction {
  using Scalar = double;
  enum { NUM_RESIDUALS = 3, NUM_PARAMETERS = 3 };
  const CatenaryBalance* balance;
  mutable LastEvaluation<3> last;  // a cache: TinySolver calls the function as const
  mutable std::vector<CatenaryPull> pulls;

  bool evaluate(const double* x) const {
    if (!last.holds(x)) {
      last.x = Eigen::Map<const Vec3>(x);
      last.stored = true;
      last.valid = catenary_force_balance(*balance, last.x, &last.residual, &last.jacobian, &pulls);
    }
    return last.valid;
  }
  bool operator()(const double* x, double* residual, double* jacobian) const {
    if (!evaluate(x)) {
      reject_step<3>(residual, jacobian);
      return false;
    }
    Eigen::Map<Vec3>{residual} = last.residual;
    if (jacobian != nullptr) Eigen::Map<Mat3>{jacobian} = last.jacobian;
    return true;
  }
};

}  // namespace

CatenarySolve solve_catenary_balance(const CatenaryBalance& balance, const Vec3& start, int max_iterations) {
  CatenaryFunction function{&balance, {}, {}};
  Eigen::Vector3d x = start;
  CatenarySolve out;
  // The starts are mostly the straight model's equilibria, within Newton's basin: damping 1e-6
  // rather than 1e-4 saves a step (a catenary per cable) on most poses; from a start farther
  // away (the desired pose, a last resort) LM raises the damping as steps fail.
  out.iterations = residual_levenberg_marquardt(function, max_iterations, &x, std::numeric_limits<double>::epsilon(), 1e6);
  out.p = x;
  out.valid = function.evaluate(x.data());  // usually the last point evaluated
  if (out.valid) out.residual = function.last.residual.norm();
  out.pulls = std::move(function.pulls);
  return out;
}

void require_catenary_options(const ModelOptions& model) {
  if (model.tension_check == TensionCheck::kDesiredPose) {
    throw std::invalid_argument("--tension-at desired: the catenary model checks the tensions where the platform "
                                "rests (--tension-at solved)");
  }
  if (!model.elastic) throw std::invalid_argument("--cable-model catenary needs elastic cables (not --rigid)");
}

}  // namespace cdpr::core
