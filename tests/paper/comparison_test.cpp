// Our numbers beside the paper's: the difference, and which quantities the paper gives for
// which robot and setting (what summary.json's "paper" entries and report.md's rows show).
#include <catch2/catch.hpp>

#include "paper/comparison.hpp"
#include "paper/comparison_output.hpp"
#include "paper/paper_values.hpp"

using namespace cdpr;

namespace {

core::Robot robot_with(const std::string& preset, core::Joint joint) {
  core::Robot robot = core::preset_robot(preset);
  robot.pulley.joint = joint;
  return robot;
}

}  // namespace

TEST_CASE("Comparison: relative difference, absolute where the paper says 0", "[paper][comparison]") {
  const paper::Comparison relative{0.11, 0.10, "Fig. 18"}, absolute{0.069, 0.0, "paper Fig. 13"};
  CHECK(relative.relative());
  CHECK(relative.difference() == Approx(0.1));
  CHECK_FALSE(absolute.relative());
  CHECK(absolute.difference() == 0.069);
  const nlohmann::json r = paper::beside_paper(relative), a = paper::beside_paper(absolute);
  CHECK(r["relative_difference"] == relative.difference());
  CHECK_FALSE(r.contains("absolute_difference"));
  CHECK(a["absolute_difference"] == 0.069);
  CHECK(a["source"] == "paper Fig. 13");
}

TEST_CASE("Comparison: the path length only on the paper's path", "[paper][comparison]") {
  const core::Robot robot = robot_with("cdpr4", core::Joint::kSR);
  const auto path = *paper::table().path("cdpr4");
  studies::PathSummary s;
  s.from = path.first;
  s.to = path.second;
  s.path_length = 7.0;
  const auto on_path = paper::path_length_beside_paper(robot, s);
  REQUIRE(on_path);
  CHECK(on_path->paper == 7.07);
  s.to = core::Vec3(0, 0, 4);
  CHECK_FALSE(paper::path_length_beside_paper(robot, s));
}

TEST_CASE("Comparison: Fig. 12 gives the centre and one extreme, at z = 2.5 m only", "[paper][comparison]") {
  studies::PlaneSummary s;
  s.z = paper::table().plane_z;
  s.min_error = 0.03;
  s.max_error = 0.09;
  s.centre_error = 0.09;
  const paper::PlaneBesidePaper dr = paper::plane_beside_paper(robot_with("cdpr4", core::Joint::kDR), s);
  REQUIRE(dr.centre_error);
  REQUIRE(dr.min_error);
  CHECK_FALSE(dr.max_error);
  CHECK(dr.min_error->ours == 0.03);
  const paper::PlaneBesidePaper sr = paper::plane_beside_paper(robot_with("cdpr4", core::Joint::kSR), s);
  CHECK(sr.max_error);
  CHECK_FALSE(sr.min_error);
  // CDPR3_DR: "minimum in an intermediate area", no number.
  CHECK_FALSE(paper::plane_beside_paper(robot_with("cdpr3", core::Joint::kDR), s).centre_error);
  s.z = 3.0;
  CHECK_FALSE(paper::plane_beside_paper(robot_with("cdpr4", core::Joint::kSR), s).centre_error);
}

TEST_CASE("Comparison: slopes where fitted, the line's index where that search ran", "[paper][comparison]") {
  paper::JointOptimum j;
  j.joint = core::Joint::kDR;
  j.per_r_p.line = sensitivity::OriginLineFit{1.2, 0.0, 0.0};
  j.best = {"grid", 0.08, 0.1, 0.024, std::nullopt};
  j.candidates = {j.best};
  const paper::LinesBesidePaper lines = paper::lines_beside_paper(j);
  REQUIRE(lines.per_r_p);
  CHECK(lines.per_r_p->paper == paper::table().optimum(core::Joint::kDR)->slope);
  CHECK_FALSE(lines.per_h);
  CHECK_FALSE(lines.followed);
  CHECK_FALSE(paper::optimum_beside_paper(j).line_in_field_index);
  j.candidates.push_back({"on_line", 0.082, 0.1, 0.0235, false});
  const paper::OptimumBesidePaper optimum = paper::optimum_beside_paper(j);
  REQUIRE(optimum.line_in_field_index);
  CHECK(optimum.line_in_field_index->ours == 0.0235);
  CHECK(optimum.index.ours == 0.024);
}
