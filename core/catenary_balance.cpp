#include "core/catenary_balance.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "core/cable_geometry.hpp"
#include "core/cable_law.hpp"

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
  const auto k = static_cast<std::size_t>(i);
  const CableGeometry<double> g = cable_geometry<double, GeometryOutputs::kLengths>(robot.pulleys[k], robot.winches[k], robot.pulley_of(i), P,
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

}  // namespace cdpr::core
