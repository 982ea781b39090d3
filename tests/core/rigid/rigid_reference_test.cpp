// Properties the independent rigid-platform reference (rigid_reference.hpp) must have to be
// trusted as a reference: MODEL.md §7's lengths, the standard model as the h = r_p = 0 limit,
// the force and moment balance at its minima (computed from the tensions and the cable
// directions, not from V), the E → ∞ limit, stability, independence of the start, and the
// point-mass limit against MODEL.md §7's CDPR3 DEGM_E row.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "tests/core/rigid_reference.hpp"

namespace rr = cdpr::test::rigid_reference;
using rr::Vec3;

namespace {

constexpr double kDeg = rr::kPi / 180.0;

// The CoGiRo poses of the brief: level at the centre, tilted at the centre, tilted off-centre.
std::vector<rr::Pose> cogiro_poses() {
  const rr::Mat3 tilt = rr::rotation_rpy(5.0 * kDeg, -3.0 * kDeg, 10.0 * kDeg);
  return {{Vec3(0.0, 0.0, 2.0), rr::Mat3::Identity()},
          {Vec3(0.0, 0.0, 2.0), tilt},
          {Vec3(2.0, -1.5, 1.5), tilt},
          {Vec3(2.0, -1.5, 1.5), rr::Mat3::Identity()}};
}

// The wrench residual in the solver's coordinates: (force, Rᵀ moment), which is −∇V.
rr::Vec6 local_wrench(const rr::Vec6& w, const rr::Mat3& R) {
  rr::Vec6 out;
  out << w.head<3>(), R.transpose() * w.tail<3>();
  return out;
}

}  // namespace

TEST_CASE("rigid reference: CDPR4 SR lengths of MODEL.md §7", "[rigid_reference]") {
  const rr::Robot robot = rr::cdpr4_point_mass(rr::Joint::sr, 0.1, 0.0665);
  const Vec3 p(0.5, -0.3, 1.0);
  const double L_TS[4] = {10.462600, 9.983974, 10.276362, 10.730620};
  const double L_TE[4] = {10.555514, 10.093027, 10.374878, 10.816600};
  for (int i = 0; i < 4; ++i) {
    CHECK(std::abs(rr::standard_length(robot.cables[i], p) - L_TS[i]) < 6e-7);
    CHECK(std::abs(rr::total_length(robot.cables[i], p) - L_TE[i]) < 6e-7);
  }
}

TEST_CASE("rigid reference: h = r_p = 0 and joint none are the standard model", "[rigid_reference]") {
  rr::Robot robot = rr::cogiro(rr::Joint::sr);
  for (rr::Cable& cable : robot.cables) cable.h = cable.r_p = 0.0;
  const rr::Robot none = rr::cogiro(rr::Joint::none);
  for (double x = -3.0; x <= 3.0; x += 1.5)
    for (double y = -2.0; y <= 2.0; y += 1.0)
      for (double z = 0.5; z <= 4.5; z += 1.0)
        for (std::size_t i = 0; i < robot.cables.size(); ++i) {
          const Vec3 B(x, y, z);
          const double expected = (B - robot.cables[i].A).norm() + (robot.cables[i].A - robot.cables[i].C).norm();
          CHECK(std::abs(rr::total_length(robot.cables[i], B) - expected) < 1e-12);
          CHECK(rr::total_length(none.cables[i], B) == expected);
        }
}

TEST_CASE("rigid reference: tangent points are on the sheave and dL/dB is the D→B direction",
          "[rigid_reference]") {
  const rr::Robot robot = rr::cogiro(rr::Joint::sr);
  const Vec3 B(1.3, -0.7, 2.2);
  for (const rr::Cable& cable : robot.cables) {
    const rr::CableGeometry geo = rr::cable_geometry(cable, B);
    REQUIRE(geo.valid);
    CHECK(geo.wrap > 0.0);
    CHECK(geo.wrap < rr::kPi);  // below the pulleys the cable wraps less than half a turn
    const Vec3 u = Vec3(B.x() - cable.A.x(), B.y() - cable.A.y(), 0.0).normalized();
    const Vec3 H = cable.A + cable.h * u;
    CHECK(std::abs((geo.D - H).norm() - cable.r_p) < 1e-12);
    CHECK(std::abs((B - geo.D).dot(geo.D - H)) < 1e-12);  // B − D tangent at D
    Vec3 dLdB;
    for (int k = 0; k < 3; ++k) {
      const Vec3 e = 1e-6 * Vec3::Unit(k);
      dLdB(k) = (rr::total_length(cable, B + e) - rr::total_length(cable, B - e)) / 2e-6;
    }
    CHECK((dLdB - (B - geo.D).normalized()).norm() < 1e-8);
  }
}

TEST_CASE("rigid reference: the FD gradient of V is minus the direct wrench", "[rigid_reference]") {
  // Off equilibrium (the desired pose itself, where SR pulleys stretch the cables by ~9 cm,
  // tensions of tens of kN, and a perturbed one): the finite differences of V must agree with
  // the force and moment computed from tensions and directions.
  for (const rr::Joint joint : {rr::Joint::sr, rr::Joint::none}) {
    const rr::Robot robot = rr::cogiro(joint);
    for (const rr::Pose& des : cogiro_poses()) {
      const std::vector<double> L0 = rr::controller_lengths(robot, des);
      const rr::Pose pose{des.p + Vec3(0.01, -0.02, -0.003), des.R * rr::exp_so3(Vec3(0.01, 0.02, -0.01))};
      const rr::Vec6 g = rr::gradient(robot, L0, pose);
      const rr::Vec6 w = local_wrench(rr::wrench_residual(robot, L0, pose), pose.R);
      CHECK((g + w).norm() < 1e-7 * (1.0 + w.norm()));
    }
  }
}

TEST_CASE("rigid reference: CoGiRo equilibria balance forces and moments and are stable",
          "[rigid_reference]") {
  for (const rr::Joint joint : {rr::Joint::sr, rr::Joint::none}) {
    const rr::Robot robot = rr::cogiro(joint);
    for (const rr::Pose& des : cogiro_poses()) {
      const rr::Equilibrium eq = rr::solve(robot, des);
      INFO("joint " << static_cast<int>(joint) << " p_des " << des.p.transpose());
      REQUIRE(eq.converged);
      CHECK(eq.iterations <= 10);
      CHECK(eq.gradient_norm < 1e-6);
      const rr::Vec6 w = rr::wrench_residual(robot, eq.L0, eq.pose);
      CHECK(w.head<3>().norm() < 1e-6);  // Σ f_i + (0, 0, −M g), N
      CHECK(w.tail<3>().norm() < 1e-6);  // Σ (R b_i) × f_i + (R c) × (0, 0, −M g), N·m
      CHECK(eq.min_hessian_eigenvalue > 0.0);
      for (const double t : eq.tensions) CHECK(t >= 0.0);
      CHECK(std::abs(eq.pose.R.determinant() - 1.0) < 1e-14);
      CHECK((eq.pose.R.transpose() * eq.pose.R - rr::Mat3::Identity()).norm() < 1e-14);
    }
  }
}

TEST_CASE("rigid reference: the equilibrium does not depend on the start", "[rigid_reference]") {
  // Accuracy of the minimiser itself: from the desired pose and from a start 5-10 cm and
  // several degrees away, the same minimum to well below 1e-9 m and 1e-9 rad; also with
  // E × 1e6, which needs the stiffness continuation.
  rr::Robot stiff = rr::cogiro(rr::Joint::none);
  for (rr::Cable& cable : stiff.cables) cable.E *= 1e6;
  for (const rr::Robot& robot : {rr::cogiro(rr::Joint::sr), stiff}) {
    for (const rr::Pose& des : cogiro_poses()) {
      const rr::Equilibrium a = rr::solve(robot, des);
      const rr::Pose start{des.p + Vec3(0.05, -0.08, 0.1), rr::rotation_rpy(0.05, 0.04, -0.1) * des.R};
      const rr::Equilibrium b = rr::solve(robot, des, start);
      REQUIRE(a.converged);
      REQUIRE(b.converged);
      CHECK((a.pose.p - b.pose.p).norm() < 1e-10);
      CHECK(rr::orientation_error(a.pose.R, b.pose.R) < 1e-10);
    }
  }
}

TEST_CASE("rigid reference: with E → ∞ and joint none the platform stays at the desired pose",
          "[rigid_reference]") {
  rr::Robot robot = rr::cogiro(rr::Joint::none);
  for (rr::Cable& cable : robot.cables) cable.E *= 1e6;
  for (const rr::Pose& des : cogiro_poses()) {
    const rr::Equilibrium eq = rr::solve(robot, des);
    REQUIRE(eq.converged);
    CHECK((eq.pose.p - des.p).norm() < 1e-6);
    CHECK(rr::orientation_error(des.R, eq.pose.R) < 1e-6);
    CHECK(eq.min_hessian_eigenvalue > 0.0);
    // The balance holds relative to the ~400 N tensions (the 1e-6 N target is below the
    // rounding of V at this stiffness; the tolerance used says so).
    CHECK(rr::wrench_residual(robot, eq.L0, eq.pose).norm() < 1e-4 * 400.0);
    CHECK(eq.gradient_tolerance > 1e-6);
  }
}

TEST_CASE("rigid reference: the point-mass limit is MODEL.md §7's CDPR3 DEGM_E", "[rigid_reference]") {
  // Every b_i = 0 and c = 0 (MODEL.md §9's limit case), three cables, every tension positive:
  // §8 says the minimum of V is §5's DEGM_E, tabulated in §7 (computed independently).
  const rr::Robot robot = rr::cdpr3_point_mass(rr::Joint::sr, 0.1, 0.0665);
  const rr::Pose des{Vec3(0.3, 0.2, 2.5), rr::rotation_rpy(0.1, 0.2, 0.3)};
  const rr::Equilibrium eq = rr::solve(robot, des);
  REQUIRE(eq.converged);
  CHECK((eq.pose.p - Vec3(0.301655, 0.201240, 2.602451)).norm() < 1e-6);
  // The table gives one decimal; 1179.3 is ours (1179.3547, equal to the statics' tensions
  // at our p and at the table's p alike) truncated rather than rounded, hence 0.1 N.
  const double tensions[3] = {1179.3, 1593.8, 1621.3};
  for (int i = 0; i < 3; ++i) CHECK(std::abs(eq.tensions[i] - tensions[i]) < 0.1);
  CHECK(rr::orientation_error(des.R, eq.pose.R) == 0.0);  // undetermined: reported as R_des
  CHECK(std::abs(eq.min_hessian_eigenvalue) < 1e-6);      // ... and V is flat in ω
}

TEST_CASE("rigid reference: rotations and determinism", "[rigid_reference]") {
  const rr::Mat3 R = rr::rotation_rpy(0.1, -0.2, 0.3);
  const rr::Mat3 expected = (Eigen::AngleAxisd(0.3, Vec3::UnitZ()) * Eigen::AngleAxisd(-0.2, Vec3::UnitY()) *
                             Eigen::AngleAxisd(0.1, Vec3::UnitX())).toRotationMatrix();
  CHECK((R - expected).norm() < 1e-15);
  CHECK(std::abs(rr::orientation_error(rr::Mat3::Identity(), rr::rotation_rpy(0.0, 0.0, 0.7)) - 0.7) < 1e-15);
  CHECK(std::abs(rr::orientation_error(R, R * rr::exp_so3(Vec3(3e-10, -4e-10, 0.0))) - 5e-10) < 1e-16);
  CHECK(std::abs(rr::orientation_error(R, R * rr::exp_so3(Vec3(0.0, rr::kPi, 0.0))) - rr::kPi) < 1e-12);

  const rr::Robot robot = rr::cogiro(rr::Joint::sr);
  const rr::Pose des = cogiro_poses()[2];
  const rr::Equilibrium a = rr::solve(robot, des);
  const rr::Equilibrium b = rr::solve(robot, des);
  CHECK(a.pose.p == b.pose.p);
  CHECK(a.pose.R == b.pose.R);
  CHECK(a.tensions == b.tensions);
  CHECK(a.iterations == b.iterations);
}
