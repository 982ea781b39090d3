// The one equilibrium interface (core/equilibrium/equilibrium_model.hpp): the kind decided once, the
// pose's derivatives against re-solved central differences for every kind, a commanded set,
// and bad commands refused with their values.
#include <catch2/catch.hpp>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "core/equilibrium/equilibrium_model.hpp"
#include "core/model/parameters.hpp"
#include "tests/core/test_robots.hpp"

using namespace cdpr;

namespace {

const std::vector<std::string> kParameters = {"pulleys[1].x", "cables[2].length_offset", "cable.young_modulus",
                                              "platform_mass", "cable.law_e2"};

// The equilibrium of the same command on the robot with parameter j moved by delta.
core::Vec3 moved_pose(const core::EquilibriumModel& model, const core::Equilibrium& at, std::size_t j, double delta) {
  core::Robot robot = model.robot();
  core::EvaluationOptions options = model.options();
  const core::Parameter p(kParameters[j], robot.cable_count());
  p.apply(p.value(robot, options) + delta, &robot, &options);
  const core::EquilibriumModel moved(robot, options);
  const core::Equilibrium e = moved.solve(core::Command(at.p_des, at.commanded, at.set));
  REQUIRE(e.feasible());
  return e.p;
}

}  // namespace

TEST_CASE("Equilibrium model: pose derivatives of every kind against re-solved central differences", "[core][model]") {
  struct Kind {
    core::Robot robot;
    core::CableModel cables;
    core::Vec3 p_des;
  };
  const std::vector<Kind> kinds = {{test::make_robot("cdpr4", core::Joint::kSR), core::CableModel::kBest3, {0.5, -0.3, 1.5}},
                                   {test::make_robot("cdpr4", core::Joint::kDR), core::CableModel::kAll, {-0.4, 0.6, 2.0}},
                                   {core::preset_robot("cogiro"), core::CableModel::kBest3, {-2.4, -2.6, 2.8}}};
  for (const Kind& k : kinds) {
    core::EvaluationOptions options;
    options.model.cables = k.cables;
    const core::EquilibriumModel model(k.robot, options);
    INFO(core::to_string(model.kind()));
    const core::Equilibrium at = model.solve(core::Command(k.p_des));
    REQUIRE(at.feasible());
    const std::optional<Eigen::MatrixXd> dx = model.pose_derivatives(at, kParameters);
    REQUIRE(dx);
    CHECK(dx->rows() == (model.kind() == core::EquilibriumKind::kRigidPlatform ? 6 : 3));
    for (std::size_t j = 0; j < kParameters.size(); ++j) {
      const core::Parameter p(kParameters[j], k.robot.cable_count());
      const double v = p.value(k.robot, options);
      const double h = p.entry().unit == "m" ? 1e-4 : 1e-3 * (v != 0.0 ? std::abs(v) : k.robot.young_modulus(0));
      const core::Vec3 differences = (moved_pose(model, at, j, h) - moved_pose(model, at, j, -h)) / (2.0 * h);
      const core::Vec3 ift = dx->col(static_cast<Eigen::Index>(j)).head<3>();
      INFO(kParameters[j] << ": IFT " << ift.transpose() << ", differences " << differences.transpose());
      CHECK((ift - differences).norm() <= 1e-4 * differences.norm() + 1e-9 / h);
    }
  }
}

TEST_CASE("Equilibrium model: a commanded set, and commands refused with their values", "[core][model]") {
  const core::EquilibriumModel model(test::make_robot("cdpr4", core::Joint::kSR), core::EvaluationOptions{});
  CHECK(model.kind() == core::EquilibriumKind::kThreeCables);
  const core::Vec3 p_des(0.5, -0.3, 1.0);
  const core::Equilibrium best = model.solve(core::Command(p_des));
  REQUIRE(best.feasible());
  REQUIRE(best.set);
  // MODEL.md §7: CDPR4 SR at (0.5, -0.3, 1.0) hangs from A234 with a 112.013 mm error.
  CHECK(best.error == Approx(0.112013).margin(1e-6));
  CHECK(std::isnan(best.tensions[0]));
  CHECK(best.residual_unit == core::ResidualUnit::kMetre);
  // The same set commanded alone, with the standard lengths: the same equilibrium.
  const core::Equilibrium one = model.solve(core::Command(p_des, best.commanded, best.set));
  CHECK(one.candidates.size() == 1);
  CHECK((one.p - best.p).norm() < 1e-12);
  CHECK_THROWS_WITH(model.solve(core::Command(core::Vec3(40.0, 0.0, 1.0))), Catch::Contains("40"));
  CHECK_THROWS_WITH(model.solve(core::Command(p_des, std::vector<double>{1.0, 2.0})), Catch::Contains("length"));
  CHECK_THROWS_WITH(model.solve(core::Command(p_des, core::Mat3::Identity())), Catch::Contains("point mass"));
  core::Command oriented(p_des, best.commanded);
  oriented.R_des = core::Mat3::Identity();
  CHECK_THROWS_WITH(model.solve(oriented), Catch::Contains("point mass"));
  CHECK_THROWS_WITH(model.pose_derivatives(best, {"model.min_tension"}), Catch::Contains("model.min_tension is a model option"));
  CHECK_THROWS_WITH(model.pose_derivatives(best, {"pulley.joint"}), Catch::Contains("pulley.joint is a choice among labels"));
  const core::EquilibriumModel every(test::make_robot("cdpr4", core::Joint::kSR), [] {
    core::EvaluationOptions o;
    o.model.cables = core::CableModel::kAll;
    return o;
  }());
  CHECK_THROWS_WITH(every.solve(core::Command(p_des, best.commanded, best.set)), Catch::Contains("every-cable"));
}

TEST_CASE("Equilibrium model: solving into a reused result gives what a fresh solve gives", "[core][model]") {
  const core::Robot robot = test::make_robot("cdpr4", core::Joint::kDR);
  for (const core::CableShape shape : {core::CableShape::kStraight, core::CableShape::kCatenary}) {
    core::EvaluationOptions options;
    options.model.cable_shape = shape;
    core::Robot heavy = robot;
    heavy.cable.linear_mass = shape == core::CableShape::kCatenary ? 0.3 : 0.0;
    const core::EquilibriumModel model(heavy, options);
    core::Equilibrium reused;
    // Feasible poses, one near the top with no feasible set (every length reported), and a
    // given command between them (the general path).
    const std::vector<core::Vec3> poses = {{0.5, -0.3, 1.5}, {0.0, 0.0, 4.95}, {0.0, 0.0, 0.2}, {1.0, 1.0, 3.0}};
    for (std::size_t i = 0; i < poses.size(); ++i) {
      const core::Command command = i == 3 ? core::Command(poses[i], model.standard_lengths(poses[i]), std::nullopt)
                                           : core::Command(poses[i]);
      const core::Equilibrium fresh = model.solve(command);
      model.solve(command, &reused);
      CAPTURE(to_string(shape), i);
      CHECK(reused.status == fresh.status);
      CHECK(reused.p == fresh.p);
      CHECK(reused.error == fresh.error);
      CHECK(reused.set == fresh.set);
      CHECK(reused.iterations == fresh.iterations);
      CHECK(reused.residual == fresh.residual);
      CHECK(reused.residual_unit == fresh.residual_unit);
      REQUIRE(reused.candidates.size() == fresh.candidates.size());
      for (std::size_t k = 0; k < fresh.candidates.size(); ++k) CHECK(reused.candidates[k].p == fresh.candidates[k].p);
      REQUIRE(reused.tensions.size() == fresh.tensions.size());
      REQUIRE(reused.commanded.size() == fresh.commanded.size());
      for (std::size_t k = 0; k < fresh.tensions.size(); ++k) {
        CHECK((std::isnan(fresh.tensions[k]) ? std::isnan(reused.tensions[k]) : reused.tensions[k] == fresh.tensions[k]));
        CHECK((std::isnan(fresh.commanded[k]) ? std::isnan(reused.commanded[k]) : reused.commanded[k] == fresh.commanded[k]));
      }
    }
  }
}
