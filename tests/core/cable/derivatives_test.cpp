// Analytic Jacobian of DEGM_E against Jet autodiff and central differences.
#include <catch2/catch.hpp>

#include "core/cable/cable_derivatives.hpp"
#include "core/three_cable/cable_sets.hpp"
#include "core/three_cable/degm_problem.hpp"
#include "tests/core/test_robots.hpp"
#include "tests/tolerances.hpp"

using namespace cdpr;
using core::Vec3;
using Jet = ceres::Jet<double, 3>;

namespace {

Eigen::Matrix3d jet_jacobian(const core::DegmProblem& problem, const Vec3& p) {
  core::Vec3T<Jet> x;
  for (int k = 0; k < 3; ++k) x[k] = Jet(p[k], k);
  const auto state = core::evaluate_degm<Jet>(problem, x);
  REQUIRE(state.valid);
  Eigen::Matrix3d J;
  for (int k = 0; k < 3; ++k) J.row(k) = state.residual[k].v.transpose();
  return J;
}

Eigen::Matrix3d central_difference_jacobian(const core::DegmProblem& problem, const Vec3& p) {
  Eigen::Matrix3d J;
  const double step = test::kFiniteDifferenceStep;
  for (int c = 0; c < 3; ++c) {
    const Vec3 e = step * Vec3::Unit(c);
    J.col(c) = (core::evaluate_degm<double>(problem, p + e).residual -
                core::evaluate_degm<double>(problem, p - e).residual) /
               (2 * step);
  }
  return J;
}

}  // namespace

TEST_CASE("DEGM_E Jacobian: analytic = Jet = central differences", "[core][derivatives]") {
  for (const char* preset : {"cdpr3", "cdpr4"}) {
    for (core::Joint joint : {core::Joint::kNone, core::Joint::kSR, core::Joint::kDR}) {
      for (bool exact : {false, true}) {
        if (exact && joint != core::Joint::kDR) continue;
        INFO(preset << " " << core::to_string(joint) << (exact ? " exact" : ""));
        const core::Robot robot = test::make_robot(preset, joint, 0.15, 0.098);
        core::ModelOptions model;
        model.exact_dr = exact;
        for (const Vec3& p : core::random_frame_points(robot, 60, 13, 0.3)) {
          for (const core::CableSet& set : core::candidate_sets(robot, p)) {
            const core::DegmProblem problem = core::make_degm_problem(robot, set, p, model);
            const Vec3 at = p + Vec3(0.01, -0.02, 0.05);  // away from p_des: tensions matter
            const auto state = core::evaluate_degm<double>(problem, at);
            if (!state.valid) continue;
            const Eigen::Matrix3d jet = jet_jacobian(problem, at);
            const Eigen::Matrix3d fd = central_difference_jacobian(problem, at);
            INFO("p " << at.transpose());
            CHECK((jet - fd).cwiseAbs().maxCoeff() < test::kFiniteDifferenceMatch);
            if (!exact) {
              const Eigen::Matrix3d analytic = core::degm_jacobian(problem, at, state);
              CHECK((analytic - jet).cwiseAbs().maxCoeff() < 1e-12);
            }
          }
        }
      }
    }
  }
}

TEST_CASE("Cable derivatives: grad L_TE is u_E for SR, du_E/dp matches Jets",
          "[core][derivatives]") {
  for (core::Joint joint : {core::Joint::kSR, core::Joint::kDR}) {
    const core::Robot robot = test::make_robot("cdpr4", joint);
    for (const Vec3& p : core::random_frame_points(robot, 100, 17)) {
      core::Vec3T<Jet> x;
      for (int k = 0; k < 3; ++k) x[k] = Jet(p[k], k);
      for (int i = 0; i < 4; ++i) {
        const auto g =
            core::cable_geometry<double>(robot.pulleys[i], robot.winches[i], robot.pulley, p);
        const auto gj =
            core::cable_geometry<Jet>(robot.pulleys[i], robot.winches[i], robot.pulley, x);
        const core::CableDerivatives d =
            core::cable_derivatives(robot.pulleys[i], robot.winches[i], robot.pulley, p, g);
        CHECK((d.grad_L_TE.transpose() - gj.L_TE.v).cwiseAbs().maxCoeff() < 1e-12);
        if (joint == core::Joint::kSR) {
          CHECK((d.grad_L_TE.transpose() - g.u_E).cwiseAbs().maxCoeff() < 1e-12);
        }
        for (int r = 0; r < 3; ++r) {
          CHECK((d.du_E_dp.row(r).transpose() - gj.u_E[r].v).cwiseAbs().maxCoeff() < 1e-12);
        }
      }
    }
  }
}
