// The pulley concept: every joint named and parsed, where the sheave centre sits, how it
// moves (against Jets and central differences), what a valid design is.
#include <catch2/catch.hpp>

#include <set>

#include "core/cable/pulley.hpp"
#include "tests/tolerances.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;
using Jet2 = ceres::Jet<double, 2>;

TEST_CASE("Pulley: every joint has a name that parses back, and a paper name", "[core][pulley]") {
  std::set<std::string> names, displays;
  for (core::Joint joint : core::kJoints) {
    CHECK(core::parse_joint(core::to_string(joint)) == joint);
    names.insert(core::to_string(joint));
    displays.insert(core::display_name(joint));
  }
  CHECK(names.size() == core::kJoints.size());
  CHECK(displays.size() == core::kJoints.size());
  CHECK(core::parse_joint("DR") == core::Joint::kDR);
  CHECK_THROWS_WITH(core::parse_joint("ball"), Contains("joint \"ball\" is not one of none, sr, dr"));
}

TEST_CASE("Pulley: the sheave centre of each joint in the pulley plane", "[core][pulley]") {
  const Eigen::Vector2d P(1.7, -3.1);
  CHECK(core::pulley_centre<double>({core::Joint::kNone, 0.0, 0.0}, P).norm() == 0.0);
  CHECK(core::pulley_centre<double>({core::Joint::kSR, 0.12, 0.05}, P) == Eigen::Vector2d(0.12, 0.0));
  const core::PulleyDesign dr{core::Joint::kDR, 0.12, 0.05};
  const Eigen::Vector2d H = core::pulley_centre<double>(dr, P);
  // On the bisector of A->C (straight down) and A->P, at h from A.
  CHECK(H.norm() == Approx(0.12).epsilon(1e-14));
  const double to_down = std::acos(H.normalized().dot(Eigen::Vector2d(0, -1)));
  const double to_p = std::acos(H.normalized().dot(P.normalized()));
  CHECK(to_down == Approx(to_p).epsilon(1e-12));
  CHECK(core::centre_moves_in_plane(core::Joint::kDR));
  CHECK_FALSE(core::centre_moves_in_plane(core::Joint::kSR));
  CHECK(core::effective_lever_arm({core::Joint::kNone, 0.0, 0.0}) == 0.0);
}

TEST_CASE("Pulley: dH/dP matches Jets and central differences for every joint", "[core][pulley]") {
  const Eigen::Vector2d P(2.3, -1.4);
  for (core::Joint joint : core::kJoints) {
    const core::PulleyDesign pulley{joint, joint == core::Joint::kNone ? 0.0 : 0.1, joint == core::Joint::kNone ? 0.0 : 0.04};
    const Eigen::Matrix2d analytic = core::pulley_centre_derivative(pulley, P);
    const core::Vec2T<Jet2> x(Jet2(P.x(), 0), Jet2(P.y(), 1));
    const core::Vec2T<Jet2> H = core::pulley_centre<Jet2>(pulley, x);
    Eigen::Matrix2d jets, central;
    for (int r = 0; r < 2; ++r) jets.row(r) = H[r].v.transpose();
    const double step = test::kFiniteDifferenceStep;
    for (int c = 0; c < 2; ++c) {
      const Eigen::Vector2d e = step * Eigen::Vector2d::Unit(c);
      central.col(c) = (core::pulley_centre<double>(pulley, P + e) - core::pulley_centre<double>(pulley, P - e)) / (2 * step);
    }
    INFO("joint " << core::to_string(joint));
    CHECK((analytic - jets).cwiseAbs().maxCoeff() < test::kRoundOff);
    CHECK((analytic - central).cwiseAbs().maxCoeff() < test::kFiniteDifferenceMatch);
  }
}

TEST_CASE("Pulley: a design is valid only within its joint's limits", "[core][pulley]") {
  CHECK_NOTHROW(core::validate(core::PulleyDesign{core::Joint::kNone, 0.0, 0.0}));
  CHECK_THROWS_WITH(core::validate(core::PulleyDesign{core::Joint::kNone, 0.1, 0.0}),
                    Contains("joint none models fixed exit points"));
  CHECK_THROWS_WITH(core::validate(core::PulleyDesign{core::Joint::kSR, 0.03, 0.05}),
                    Contains("lever arm h = 0.03 m must be at least the radius r_p = 0.05 m"));
  CHECK_THROWS_WITH(core::validate(core::PulleyDesign{core::Joint::kDR, 0.1, 0.0}), Contains("r_p = 0 must be finite and > 0"));
  CHECK_THROWS_WITH(core::validate(core::PulleyDesign{core::Joint::kDR, NAN, 0.05}), Contains("lever arm h = nan m"));
  CHECK_NOTHROW(core::validate(core::PulleyDesign{core::Joint::kDR, 0.05, 0.05}));
}
