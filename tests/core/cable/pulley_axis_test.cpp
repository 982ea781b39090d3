// Pulleys on any swivel axis (MODEL.md §11): the construction of §3 in the pulley's own frame.
// A rotation of the whole mount (A, C, a) and of the platform turns every point of the
// construction with it and keeps every length; derivatives on a tilted mount match central
// differences; a vertical axis takes the paper's path bit for bit.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include "core/cable/cable_derivatives.hpp"
#include "core/cable/cable_geometry.hpp"

using namespace cdpr;
using core::Vec3;

namespace {

const core::Mat3 kTurn = (Eigen::AngleAxisd(0.7, Vec3(0.3, -0.5, 0.8).normalized()) *
                          Eigen::AngleAxisd(-1.9, Vec3::UnitX())).toRotationMatrix();

core::CableMount vertical_mount() { return core::CableMount::on_axis(Vec3(1.0, -2.0, 5.0), Vec3(1.0, -2.0, 0.0), Vec3::UnitZ()); }

// The vertical mount turned by kTurn about the origin.
core::CableMount turned_mount() {
  const core::CableMount v = vertical_mount();
  return core::CableMount::on_axis(kTurn * v.A, kTurn * v.C, kTurn * Vec3::UnitZ());
}

}  // namespace

TEST_CASE("Pulley axis: a turned mount turns the construction with it and keeps every length", "[core][axis]") {
  const Vec3 p(0.3, 0.4, 2.0);
  for (const core::Joint joint : core::kJoints) {
    const core::PulleyDesign pulley = joint == core::Joint::kNone ? core::PulleyDesign{joint, 0.0, 0.0}
                                                                  : core::PulleyDesign{joint, 0.1, 0.0665};
    for (const bool exact : {false, true}) {
      const core::CableGeometry<double> a = core::cable_geometry<double>(vertical_mount(), pulley, p, exact);
      const core::CableGeometry<double> b = core::cable_geometry<double>(turned_mount(), pulley, Vec3(kTurn * p), exact);
      REQUIRE(a.valid());
      REQUIRE(b.valid());
      CAPTURE(core::to_string(joint), exact);
      CHECK(b.L_TE == Approx(a.L_TE).epsilon(1e-13));
      CHECK(b.l_d == Approx(a.l_d).epsilon(1e-12));
      CHECK(b.gamma == Approx(a.gamma).epsilon(1e-12));
      CHECK((b.D - kTurn * a.D).norm() < 1e-12);
      CHECK((b.H - kTurn * a.H).norm() < 1e-12);
      CHECK((b.K - kTurn * a.K).norm() < 1e-12);
      CHECK((b.u_E - kTurn * a.u_E).norm() < 1e-13);
    }
  }
}

TEST_CASE("Pulley axis: a platform above a turned pulley still has its tangent construction", "[core][axis]") {
  // A pulley on the floor, axis +z, cable from a winch below: the platform above it (MODEL.md §11).
  const core::CableMount floor_pulley = core::CableMount::on_axis(Vec3(-4, 3, 1), Vec3(-4, 3, 0), Vec3::UnitZ());
  const core::PulleyDesign sr{core::Joint::kSR, 0.1, 0.0665};
  const core::CableGeometry<double> g = core::cable_geometry<double>(floor_pulley, sr, Vec3(0, 0, 3));
  REQUIRE(g.valid());
  CHECK(g.u_E.z() > 0.0);  // the free cable rises from D to the platform
  CHECK(g.L_TE > (Vec3(0, 0, 3) - floor_pulley.A).norm());
}

TEST_CASE("Pulley axis: analytic derivatives on a tilted mount match central differences", "[core][axis]") {
  const core::CableMount mount = turned_mount();
  const Vec3 p = kTurn * Vec3(0.3, 0.4, 2.0);
  for (const core::Joint joint : {core::Joint::kSR, core::Joint::kDR}) {
    const core::PulleyDesign pulley{joint, 0.1, 0.0665};
    const core::CableGeometry<double> g = core::cable_geometry<double, core::GeometryOutputs::kLengths>(mount, pulley, p);
    const core::CableDerivatives d = core::cable_derivatives(mount, pulley, p, g);
    const double step = 1e-6;
    for (int k = 0; k < 3; ++k) {
      Vec3 dp = Vec3::Zero();
      dp[k] = step;
      const auto plus = core::cable_geometry<double, core::GeometryOutputs::kLengths>(mount, pulley, Vec3(p + dp));
      const auto minus = core::cable_geometry<double, core::GeometryOutputs::kLengths>(mount, pulley, Vec3(p - dp));
      CAPTURE(core::to_string(joint), k);
      CHECK(d.grad_L_TE(k) == Approx((plus.L_TE - minus.L_TE) / (2 * step)).margin(1e-8));
      CHECK((d.du_E_dp.col(k) - (plus.u_E - minus.u_E) / (2 * step)).norm() < 1e-7);
    }
  }
}

TEST_CASE("Pulley axis: +z takes the paper's path, bit for bit", "[core][axis]") {
  const core::CableMount m = vertical_mount();
  CHECK(m.vertical);
  CHECK(m.to_local == core::Mat3::Identity());
  const core::PulleyDesign dr{core::Joint::kDR, 0.1, 0.0665};
  const Vec3 p(0.3, 0.4, 2.0);
  const core::CableGeometry<double> a = core::cable_geometry<double>(m, dr, p);
  const core::CableGeometry<double> b = core::cable_geometry<double>(m.A, m.C, dr, p);
  CHECK(a.L_TE == b.L_TE);
  CHECK(a.D == b.D);
  CHECK(a.u_E == b.u_E);
}
