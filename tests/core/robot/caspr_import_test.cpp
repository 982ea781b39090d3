// Robots of CASPR's library (examples/caspr/, copied from CASPR): the published numbers land in
// the robot, what CASPR does not describe comes from the options and is recorded, and what cdpr
// does not model is refused naming the element and its line.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "core/robot/caspr_import.hpp"
#include "core/robot/frame.hpp"
#include "core/robot/robot_file.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;
using core::Vec3;

namespace {

std::string caspr_file(const std::string& name) {
  std::ifstream in(std::string(CDPR_SOURCE_DIR) + "/examples/caspr/" + name);
  REQUIRE(in);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

core::Robot import_robot(const std::string& robot, const core::CasprImportOptions& options = {}) {
  return core::import_caspr(caspr_file(robot + "_bodies.xml"), robot + "_bodies.xml", caspr_file(robot + "_cables.xml"),
                            robot + "_cables.xml", options);
}

std::string caspr_edited(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

std::string import_error(const std::string& bodies, const std::string& cables) {
  try {
    core::import_caspr(bodies, "b.xml", cables, "c.xml", {});
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("CASPR import: IPAnema 2 carries CASPR's published numbers", "[core][caspr]") {
  const core::Robot r = import_robot("IPAnema_2");
  CHECK(r.name == "IPAnema 2 (Fraunhofer IPA)");
  REQUIRE(r.cable_count() == 8);
  CHECK(r.pulleys[0] == Vec3(-4.0, 3.0, 5.0));  // cable 1, link 0
  CHECK(r.anchors[0] == Vec3(-0.65, 0.125, 0.25));  // cable 1, link 1
  CHECK(r.pulleys[4] == Vec3(-4.0, 3.0, 1.0));  // cable 5: a lower pulley
  CHECK(r.platform_mass == 10.0);
  CHECK(r.center_of_mass == Vec3(0.0, 0.0, 0.5));
  CHECK(r.cable.max_tension == 200.0);
  CHECK(r.cable.min_tension == 0.0);
  CHECK(r.rigid_platform());
  // Fully constrained: the frame spans the pulleys' heights within q_min and q_max.
  const core::Frame frame(r);
  CHECK(frame.floor() == 1.0);
  CHECK(frame.ceiling() == 5.0);
  // What CASPR does not give: the options' defaults, recorded.
  CHECK(r.pulley.joint == core::Joint::kSR);
  CHECK(r.pulley.lever_arm == 0.100);
  CHECK(r.cable.young_modulus == 110e9);
  CHECK(r.winches[0] == Vec3(-4.0, 3.0, 4.0));  // 1 m behind A_1 on +z
  bool recorded = false;
  for (const auto& [field, origin] : r.sources) recorded = recorded || (field == "pulley" && origin.find("--joint sr") != std::string::npos);
  CHECK(recorded);
  CHECK(core::robot_to_json(core::parse_robot_json(core::robot_to_json(r), "back.json")) == core::robot_to_json(r));
}

TEST_CASE("CASPR import: a suspended robot hangs below its pulleys down to q_min", "[core][caspr]") {
  const core::Robot r = import_robot("CoGiRo");
  CHECK(r.cable_count() == 8);
  CHECK_FALSE(r.ceiling);
  CHECK(r.floor == 0.0);
  CHECK(r.platform_mass == 91.058);
}

TEST_CASE("CASPR import: com attachments, cable sets, options", "[core][caspr]") {
  // MACARM's attachments are given about the centre of mass (attachment_reference="com"): with
  // its centre of mass moved, b_i = location + com.
  const std::string bodies = caspr_edited(caspr_file("MACARM_bodies.xml"), "<com_location>0 0 0</com_location>",
                                          "<com_location>0.1 -0.2 0.05</com_location>");
  const core::Robot macarm = core::import_caspr(bodies, "MACARM_bodies.xml", caspr_file("MACARM_cables.xml"),
                                                "MACARM_cables.xml", {});
  const core::Robot at_zero = import_robot("MACARM");
  REQUIRE(macarm.cable_count() == 8);
  for (int i = 0; i < 8; ++i) CHECK((macarm.anchors[i] - at_zero.anchors[i] - Vec3(0.1, -0.2, 0.05)).norm() < 1e-15);
  core::CasprImportOptions iros;
  iros.cable_set = "IROS_CASPR_2016";
  const core::Robot ipanema1 = import_robot("IPAnema_1", iros);
  CHECK(ipanema1.cable_count() == 8);
  CHECK(ipanema1.anchors != import_robot("IPAnema_1").anchors);
  core::CasprImportOptions unknown;
  unknown.cable_set = "nope";
  CHECK_THROWS_WITH(import_robot("IPAnema_1", unknown), Contains("no cable_set \"nope\"") && Contains("IROS_CASPR_2016"));
  core::CasprImportOptions tilted;
  tilted.pulley = {core::Joint::kDR, 0.08, 0.05};
  tilted.lower_axis = Vec3(0.0, 0.0, -1.0);
  tilted.dead_length = 2.0;
  const core::Robot r = import_robot("IPAnema_2", tilted);
  CHECK(r.axis(0) == Vec3::UnitZ());
  CHECK(r.axis(4) == Vec3(0.0, 0.0, -1.0));
  CHECK(r.winches[4] == Vec3(-4.0, 3.0, 3.0));  // 2 m behind the lower pulley, above it
  CHECK(r.pulley.joint == core::Joint::kDR);
}

TEST_CASE("CASPR import: what cdpr does not model is refused, naming the element and the line", "[core][caspr]") {
  const std::string bodies = caspr_file("IPAnema_2_bodies.xml"), cables = caspr_file("IPAnema_2_cables.xml");
  CHECK_THROWS_WITH(core::import_caspr("<bodies_system><links>", "b.xml", cables, "c.xml", {}), Contains("b.xml:1: malformed XML"));
  const std::string two = caspr_edited(bodies, "</links>", "<link_rigid num=\"2\"/></links>");
  CHECK_THAT(import_error(two, cables), Contains("b.xml:4: <links>: 2 links") && Contains("single-body"));
  const std::string revolute = caspr_edited(bodies, "SPATIAL_EULER_XYZ", "REVOLUTE_Z");
  CHECK_THAT(import_error(revolute, cables), Contains("b.xml:6: <joint>") && Contains("REVOLUTE_Z"));
  const std::string spring = "<cables default_cable_set=\"s\">\n<cable_set id=\"s\">\n<cable_linear_spring name=\"1\"/>\n"
                             "</cable_set>\n</cables>";
  CHECK_THAT(import_error(bodies, spring), Contains("c.xml:3: <cable_linear_spring>") && Contains("not imported"));
  const std::string link2 = caspr_edited(cables, "<link>1</link>", "<link>2</link>");
  CHECK_THAT(import_error(bodies, link2), Contains("c.xml:") && Contains("link 2"));
  const std::string word = caspr_edited(cables, "<force_max>200</force_max>", "<force_max>lots</force_max>");
  CHECK_THAT(import_error(bodies, word), Contains("<force_max>: expected 1 number, got \"lots\""));
  const std::string point = caspr_edited(cables, "-4.0 3.0 5.0", "-4.0 3.0");
  CHECK_THAT(import_error(bodies, point), Contains("<location>: expected 3 numbers"));
  CHECK_THAT(import_error(cables, cables), Contains("root element must be <bodies_system>"));
  const std::string pulley = caspr_edited(cables, "</attachments>", "</attachments><base_rotating_pulley/>");
  CHECK_THAT(import_error(bodies, pulley), Contains("<base_rotating_pulley>") && Contains("does not import"));
  const std::string twice = caspr_edited(cables, "<attachment>", "<attachment><link>0</link><location>1 1 1</location></attachment><attachment>");
  CHECK_THAT(import_error(bodies, twice), Contains("a second attachment to link 0"));
}
