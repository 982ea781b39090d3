// Geometric properties of the per-cable IGM_E (MODEL.md §3) at seeded random poses.
#include <catch2/catch.hpp>

#include "core/cable/cable_geometry.hpp"
#include "tests/core/test_robots.hpp"
#include "tests/tolerances.hpp"

using namespace cdpr;
using core::Vec3;

TEST_CASE("IGM_E: l_E is tangent to the sheave at D, K and D lie on the sheave",
          "[core][geometry]") {
  for (const char* preset : {"cdpr3", "cdpr4"}) {
    for (core::Joint joint : {core::Joint::kSR, core::Joint::kDR}) {
      for (bool exact : {false, true}) {
        if (exact && joint == core::Joint::kSR) continue;
        const core::Robot robot = test::make_robot(preset, joint);
        for (const Vec3& p : core::random_frame_points(robot, 200, 7)) {
          for (int i = 0; i < robot.cable_count(); ++i) {
            const auto g = core::cable_geometry<double>(robot.pulleys[i], robot.winches[i],
                                                        robot.pulley, p, exact);
            REQUIRE(g.valid());
            const double r = robot.pulley.radius;
            CHECK(std::abs((g.D - g.H).norm() - r) < test::kRoundOff);
            CHECK(std::abs((g.K - g.H).norm() - r) < test::kRoundOff);
            // l_E perpendicular to HD; the dead length perpendicular to HK.
            CHECK(std::abs((p - g.D).dot(g.D - g.H)) < test::kRoundOff);
            CHECK(std::abs((g.K - robot.winches[i]).dot(g.K - g.H)) < test::kRoundOff);
            CHECK(g.gamma > 0.0);
            CHECK(g.gamma < 2 * M_PI);
            CHECK(g.L_TE == Approx(g.l_E + g.l_d + g.gamma * r).epsilon(1e-15));
            CHECK(std::abs(g.u_E.norm() - 1.0) < test::kRoundOff);
            // Everything lies in the vertical plane through A_i and P.
            const Vec3 normal = (p - robot.pulleys[i]).cross(Vec3::UnitZ()).normalized();
            for (const Vec3& q : {g.H, g.D, g.K}) {
              CHECK(std::abs((q - robot.pulleys[i]).dot(normal)) < test::kRoundOff);
            }
            if (joint == core::Joint::kDR && !exact) {
              // The paper's equilibrium: H on the bisector of the rays A->C and A->P.
              const Vec3 a_c = (robot.winches[i] - robot.pulleys[i]).normalized();
              const Vec3 a_p = (p - robot.pulleys[i]).normalized();
              const Vec3 a_h = (g.H - robot.pulleys[i]).normalized();
              CHECK(std::abs(a_h.dot(a_c) - a_h.dot(a_p)) < test::kRoundOff);
              CHECK(g.beta < 0.0);
            }
            if (exact) {
              // Exact equilibrium: the two cable tensions' resultant passes through A.
              const Vec3 u_KC = (robot.winches[i] - g.K).normalized();
              const Vec3 a_h = (g.H - robot.pulleys[i]).normalized();
              CHECK((u_KC + g.u_E).normalized().cross(a_h).norm() < 1e-10);
            }
          }
        }
      }
    }
  }
}

TEST_CASE("IGM_E: SR dead length and entry point K are constant in the pulley frame",
          "[core][geometry]") {
  const core::Robot robot = test::make_robot("cdpr4", core::Joint::kSR);
  const auto first = core::cable_geometry<double>(robot.pulleys[0], robot.winches[0],
                                                  robot.pulley, Vec3(0.3, 0.1, 2.0));
  for (const Vec3& p : core::random_frame_points(robot, 300, 11)) {
    const auto g =
        core::cable_geometry<double>(robot.pulleys[0], robot.winches[0], robot.pulley, p);
    REQUIRE(g.valid());
    CHECK(std::abs(g.l_d - first.l_d) < test::kRoundOff);
    CHECK(std::abs(g.theta_K - first.theta_K) < test::kRoundOff);
    CHECK(g.beta == 0.0);
    // The lever arm is horizontal: H at the height of A, h away from the axis.
    CHECK(std::abs(g.H.z() - robot.pulleys[0].z()) < test::kRoundOff);
    CHECK(std::abs((g.H - robot.pulleys[0]).norm() - robot.pulley.lever_arm) < test::kRoundOff);
  }
}

TEST_CASE("IGM_E: DR dead length moves with the pose", "[core][geometry]") {
  const core::Robot robot = test::make_robot("cdpr4", core::Joint::kDR);
  const auto near = core::cable_geometry<double>(robot.pulleys[0], robot.winches[0],
                                                 robot.pulley, Vec3(-2.0, -2.0, 1.0));
  const auto far = core::cable_geometry<double>(robot.pulleys[0], robot.winches[0],
                                                robot.pulley, Vec3(2.0, 2.0, 1.0));
  CHECK(std::abs(near.l_d - far.l_d) > 1e-4);
}

TEST_CASE("IGM_E: alpha follows eq. (4)'s sign convention", "[core][geometry]") {
  const core::Robot robot = test::make_robot("cdpr4", core::Joint::kSR);
  // From A1 = (-2.5, -2.5, 5) towards +x and +y: u = (1, 1)/sqrt 2, alpha = atan2(-u_y, u_x).
  const auto g = core::cable_geometry<double>(robot.pulleys[0], robot.winches[0], robot.pulley,
                                              Vec3(0.0, 0.0, 2.0));
  CHECK(g.alpha == Approx(-M_PI / 4));
}

TEST_CASE("IGM_E: a pose on a swivel axis is inaccessible", "[core][geometry]") {
  const core::Robot robot = test::make_robot("cdpr4", core::Joint::kSR);
  const auto g = core::cable_geometry<double>(robot.pulleys[1], robot.winches[1], robot.pulley,
                                              Vec3(2.5, -2.5, 2.0));
  CHECK(g.status == core::GeometryStatus::kOnSwivelAxis);
  // Within r_p of the sheave centre: no tangent line.
  const auto inside = core::cable_geometry<double>(robot.pulleys[1], robot.winches[1],
                                                   robot.pulley, Vec3(2.5 - 0.1, -2.5, 4.99));
  CHECK(inside.status == core::GeometryStatus::kInsideSheave);
}
