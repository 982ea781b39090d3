// No option accepted and ignored (issue "One model spine", item 6): every combination of model
// kind (three cables, every cable of a point mass, a rigid platform) x cable shape (straight,
// catenary) x cable law (linear, polynomial) x joint (none, SR, DR, exact DR) either works or is
// refused, before any work, by a message naming it. "Works" is checked by its consumers'
// properties on one model interface: the solve is feasible and obeys its equations; the
// compensated lengths, solved back by the same model, reach p_des to 1e-7 m; a simulated
// campaign with noise sigma, fitted from the nominal, recovers a perturbed truth within 3
// sigma with a residual RMS of about sigma.
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/equilibrium/equilibrium_model.hpp"
#include "core/model/parameters.hpp"
#include "core/robot/random_points.hpp"
#include "studies/calibration/calibration_fit.hpp"
#include "studies/calibration/measurement_simulation.hpp"
#include "tests/sanitized.hpp"

using namespace cdpr;

namespace {

enum class Shape { kStraight, kCatenary };
enum class Law { kLinear, kPolynomial };

struct Combination {
  core::EquilibriumKind kind;
  Shape shape;
  Law law;
  std::string joint;  ///< "none", "sr", "dr" or "exact-dr"
  std::string name() const {
    return fmt::format("{} x {} x {} x {}", core::to_string(kind), shape == Shape::kCatenary ? "catenary" : "straight",
                       law == Law::kPolynomial ? "polynomial" : "linear", joint);
  }
};

// The 16 combinations of one kind.
std::vector<Combination> combinations_of(core::EquilibriumKind kind) {
  std::vector<Combination> out;
  for (const Shape shape : {Shape::kStraight, Shape::kCatenary}) {
    for (const Law law : {Law::kLinear, Law::kPolynomial}) {
      for (const char* joint : {"none", "sr", "dr", "exact-dr"}) out.push_back({kind, shape, law, joint});
    }
  }
  return out;
}

struct Setup {
  core::Robot robot;
  core::EvaluationOptions options;
  core::Vec3 lo, hi;  ///< a box of desired poses well inside the robot's workspace
};

Setup setup_of(const Combination& c) {
  Setup s{core::preset_robot(c.kind == core::EquilibriumKind::kRigidPlatform ? "cogiro" : "cdpr4"), {}, {}, {}};
  if (c.kind == core::EquilibriumKind::kRigidPlatform) {
    s.lo = core::Vec3(-4.5, -4.2, 2.0);
    s.hi = core::Vec3(-0.5, -1.0, 3.6);
  } else {
    s.lo = core::Vec3(-1.5, -1.5, 1.0);
    s.hi = core::Vec3(1.5, 1.5, 3.0);
  }
  if (c.kind == core::EquilibriumKind::kEveryCable) s.options.model.cables = core::CableModel::kAll;
  const core::Parameter joint("pulley.joint", s.robot.cable_count());
  joint.apply(c.joint == "exact-dr" ? "dr" : c.joint, &s.robot, &s.options);
  s.options.model.exact_dr = c.joint == "exact-dr";
  if (c.shape == Shape::kCatenary) {
    s.options.model.cable_shape = core::CableShape::kCatenary;
    s.robot.cable.linear_mass = 0.3;
  }
  if (c.law == Law::kPolynomial) s.robot.cable.law_e2 = 1.5e12;  // MODEL.md §10's fibre stiffening
  return s;
}

core::Vec3 pose_in(const Setup& s, std::uint64_t seed, std::uint64_t i) {
  core::Vec3 p;
  for (int k = 0; k < 3; ++k) p[k] = s.lo[k] + (s.hi[k] - s.lo[k]) * core::keyed_uniform(seed, i, static_cast<std::uint64_t>(k));
  return p;
}

// The compensated lengths, solved back by the same model from 5 mm away, reach p_des.
void check_compensation(const core::EquilibriumModel& model, const Setup& s) {
  int checked = 0;
  for (std::uint64_t i = 0; i < 20 && checked < 3; ++i) {
    const core::Vec3 p_des = pose_in(s, 41, i);
    const std::optional<core::CompensatedCommand> c = model.compensate(p_des);
    if (!c) continue;
    core::Command command = c->command;
    command.start_offset = core::Vec3(0.003, -0.002, -0.004);
    const core::Equilibrium e = model.solve(command);
    INFO("p_des " << p_des.transpose() << ": " << core::to_string(e.status));
    CHECK(e.feasible());
    CHECK(e.error < 1e-7);
    CHECK(e.orientation_error < 1e-7);
    ++checked;
  }
  CHECK(checked == 3);
}

// Offsets of every cable perturbed by up to 2 mm; 16 poses measured at sigma = 1e-5 m (and rad).
void check_calibration(const core::EquilibriumModel& model, const Setup& s) {
  constexpr double kSigma = 1e-5;
  core::Robot truth = s.robot;
  truth.cable_length_offset.clear();
  for (int i = 0; i < truth.cable_count(); ++i) {
    truth.cable_length_offset.push_back(0.002 * (2.0 * core::keyed_uniform(51, static_cast<std::uint64_t>(i), 0) - 1.0));
  }
  core::EvaluationOptions options = model.options();
  options.model.min_tension = 20.0;  // measured where every cable pulls
  std::vector<core::Vec3> poses;
  for (std::uint64_t i = 0; i < 400; ++i) poses.push_back(pose_in(s, 52, i));  // DR leaves a CoGiRo cable slack at most
  studies::SimulatedCampaign m =
      studies::simulate_measurements(truth, s.robot, poses, options, studies::MeasurementNoise{kSigma, kSigma, true}, 53);
  std::string skipped;
  for (const auto& [row, status] : m.skipped) skipped += " " + core::to_string(status);
  INFO("skipped:" << skipped);
  REQUIRE(m.measurements.size() >= 16);
  m.measurements.resize(16);
  const studies::CalibrationParameters parameters({"cables[*].length_offset"}, s.robot, model.options());
  const studies::CalibrationResult fit = studies::calibrate(s.robot, model.options(), m.measurements, parameters, {});
  INFO(fit.termination);
  CHECK(fit.excluded.empty());
  CHECK(fit.rms_before > 10 * kSigma);
  CHECK(fit.rms_after < 1.5 * kSigma);
  CHECK(fit.rms_after > 0.5 * kSigma);
  for (const studies::FittedParameter& p : fit.parameters) {
    const double t = core::Parameter(p.parameter.name, truth.cable_count()).value(truth, options);
    INFO(p.parameter.name << ": estimate " << p.estimate << ", truth " << t << ", sigma " << p.sigma);
    CHECK(p.identifiable);
    CHECK(std::abs(p.estimate - t) < 3.0 * p.sigma);
  }
}

// Each of the kind's combinations works or is refused; counts them.
void check_kind(core::EquilibriumKind kind, int* worked, int* refused) {
  for (const Combination& c : combinations_of(kind)) {
    INFO(c.name());
    const Setup s = setup_of(c);
    if (c.shape == Shape::kCatenary && c.law == Law::kPolynomial) {
      // The elastic catenary is the linear law's: refused where the model is built, before any work.
      CHECK_THROWS_WITH(core::EquilibriumModel(s.robot, s.options),
                        Catch::Contains("--cable-model catenary with the polynomial E2 = 1.5e+12 Pa, E3 = 0 Pa cable law"));
      ++*refused;
      continue;
    }
    const core::EquilibriumModel model(s.robot, s.options);
    REQUIRE(model.kind() == c.kind);
    const core::Equilibrium e = model.solve(core::Command{0.5 * (s.lo + s.hi)});
    CHECK(e.feasible());
    CHECK(e.residual_unit == (c.kind == core::EquilibriumKind::kThreeCables && c.shape == Shape::kStraight
                                  ? core::ResidualUnit::kMetre
                                  : core::ResidualUnit::kNewton));
    if (c.shape == Shape::kCatenary) {
      CHECK_THROWS_WITH(model.compensate(0.5 * (s.lo + s.hi)), Catch::Contains("compensation with --cable-model catenary"));
    } else {
      check_compensation(model, s);
    }
    // Under the sanitizers (10-30x slower) the fits run for SR alone (tests/sanitized.hpp).
    if (!test::kSanitized || c.joint == "sr") check_calibration(model, s);
    ++*worked;
  }
}

}  // namespace

// One test case per kind, so that they run side by side; together they are the matrix.
TEST_CASE("Three-cable model x cable shape x law x joint: works or is refused by name, for every consumer",
          "[studies][model]") {
  int worked = 0, refused = 0;
  check_kind(core::EquilibriumKind::kThreeCables, &worked, &refused);
  CHECK(worked == 12);
  CHECK(refused == 4);
}

TEST_CASE("Every-cable model x cable shape x law x joint: works or is refused by name, for every consumer",
          "[studies][model]") {
  int worked = 0, refused = 0;
  check_kind(core::EquilibriumKind::kEveryCable, &worked, &refused);
  CHECK(worked == 12);
  CHECK(refused == 4);
}

TEST_CASE("Rigid-platform model x cable shape x law x joint: works or is refused by name, for every consumer",
          "[studies][model]") {
  int worked = 0, refused = 0;
  check_kind(core::EquilibriumKind::kRigidPlatform, &worked, &refused);
  CHECK(worked == 12);
  CHECK(refused == 4);
}
