#include "studies/view/robot_scene.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "core/cable/cable_geometry.hpp"
#include "core/robot/frame.hpp"

namespace cdpr::studies {

namespace {

using core::Vec3;

constexpr int kWrapPoints = 12;  // points of the drawn wrap over a sheave

// The wrap from K to D about H in the pulley plane (spanned by u and the axis a), the sheave's
// travel of MODEL.md §3: e(θ) turning from e_K back to e_D by -γ.
std::vector<Vec3> wrap(const core::CableGeometry<double>& g, const Vec3& u, const Vec3& a, double r) {
  const auto angle = [&](const Vec3& x) { return std::atan2((x - g.H).dot(a), (x - g.H).dot(u)); };
  const double from = angle(g.K);
  std::vector<Vec3> out;
  for (int k = 0; k <= kWrapPoints; ++k) {
    const double t = from - g.gamma * k / kWrapPoints;
    out.push_back(g.H + r * (std::cos(t) * u + std::sin(t) * a));
  }
  return out;
}

SceneCable cable_at(const core::Robot& robot, int i, const Vec3& B, double tension, bool exact_dr, ScenePulley* pulley) {
  const core::CableMount mount = robot.mount(i);
  const core::PulleyDesign& design = robot.pulley_of(i);
  SceneCable c{{mount.C}, tension, tension == 0.0};
  const core::CableGeometry<double> g = core::cable_geometry<double>(mount, design, B, exact_dr);
  if (!g.valid() || !core::has_dimensions(design.joint)) {
    c.path.push_back(mount.A);
    c.path.push_back(B);
    return c;
  }
  pulley->sheave_centre = g.H;
  pulley->radius = core::effective_radius(design);
  const Vec3 along = (B - mount.A) - (B - mount.A).dot(mount.axis) * mount.axis;
  const std::vector<Vec3> arc = wrap(g, along.normalized(), mount.axis, pulley->radius);
  c.path.insert(c.path.end(), arc.begin(), arc.end());
  c.path.push_back(B);
  return c;
}

}  // namespace

RobotScene robot_scene(const core::EquilibriumModel& model, const Vec3& p_des, const std::optional<core::Mat3>& R_des) {
  const core::Robot& robot = model.robot();
  RobotScene s;
  s.robot = robot.name;
  s.max_tension = robot.cable.max_tension;
  const core::Frame frame(robot);
  s.frame_min = frame.box_min();
  s.frame_max = frame.box_max();
  s.equilibrium = model.solve(core::Command(p_des, R_des));
  const core::Equilibrium& e = s.equilibrium;
  for (int i = 0; i < robot.cable_count(); ++i) {
    ScenePulley pulley{robot.pulleys[static_cast<std::size_t>(i)], robot.axis(i), std::nullopt, 0.0};
    const Vec3 B = e.p + e.R * robot.anchor(i);
    s.anchors.push_back(B);
    s.winches.push_back(robot.winches[static_cast<std::size_t>(i)]);
    s.cables.push_back(cable_at(robot, i, B, e.tensions[static_cast<std::size_t>(i)], model.options().model.exact_dr, &pulley));
    s.pulleys.push_back(pulley);
  }
  return s;
}

SceneField read_scene_field(const std::string& csv) {
  const TextTable table = read_text_csv(csv);
  for (const char* column : {"x_des", "y_des", "z_des", "x", "y", "z", "error"}) table.require(column);
  SceneField f{csv, table.columns, {}, table.rows.size()};
  const std::size_t every = (table.rows.size() + kMaxViewRows - 1) / kMaxViewRows;
  for (std::size_t r = 0; r < table.rows.size(); r += every) f.rows.push_back(table.rows[r]);
  return f;
}

}  // namespace cdpr::studies
