#include "paper/section3.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>

#include "paper/paper_plan.hpp"
#include "paper/section3_studies.hpp"
#include "studies/path/path_codec.hpp"
#include "studies/plane/plane_codec.hpp"
#include "studies/volume/volume_codec.hpp"

namespace cdpr::paper {

using studies::StudyContext;

const Section3Configuration* Section3Result::find(const std::string& preset, core::Joint joint) const {
  for (const Section3Configuration& c : configurations) {
    if (c.robot.name == preset && c.robot.pulley.joint == joint) return &c;
  }
  return nullptr;
}

studies::VolumeSettings fig13_volume_settings() {
  studies::VolumeSettings volume;
  volume.limits = table().fig13_limits;
  return volume;
}

std::vector<core::Robot> section3_robots(const core::Robot& base) {
  std::vector<core::Robot> robots;
  for (const char* preset : {"cdpr3", "cdpr4"}) {
    for (core::Joint joint : {core::Joint::kSR, core::Joint::kDR}) {
      core::Robot robot = with_base_settings(core::preset_robot(preset), base);
      robot.pulley = base.pulley;
      robot.pulley.joint = joint;
      core::validate(robot);
      robots.push_back(robot);
    }
  }
  return robots;
}

void validate(const StudyContext& base, const Section3Settings& settings) {
  for (const core::Robot& robot : section3_robots(base.robot)) {
    const StudyContext ctx = base.with_robot(robot);
    studies::validate(ctx, path_settings(robot, settings.path_spacing));
    studies::plane_grid(ctx, settings.plane);
    studies::validate(ctx, settings.volume);
  }
}

namespace {

Section3Configuration run_configuration(const StudyContext& base, const core::Robot& robot,
                                        const Section3Settings& settings) {
  Section3Configuration c;
  c.robot = robot;
  const StudyContext ctx = base.with_robot(robot);
  c.name = ctx.configuration();
  const std::string dir = base.out_dir + "/" + c.name;
  const studies::PathSettings path = path_settings(robot, settings.path_spacing);
  const studies::VolumeSettings& volume = settings.volume;
  const bool write = settings.write;
  c.path = ctx.stage<studies::PathSummary>(c.name + "/path", fmt::format("path spacing {} write {}", path.spacing, write), [&] {
    return write ? run_path(ctx.in(dir + "/path"), path) : studies::compute_path(ctx.in(dir + "/path"), path).summary;
  });
  c.plane = ctx.stage<studies::PlaneSummary>(
      c.name + "/plane", fmt::format("plane z {} n {} write {}", settings.plane.z.value_or(NAN), settings.plane.n, write), [&] {
        return write ? run_plane(ctx.in(dir + "/plane"), settings.plane)
                     : studies::compute_plane(ctx.in(dir + "/plane"), settings.plane).summary;
      });
  c.volume = ctx.stage<studies::VolumeSummary>(
      c.name + "/volume",
      fmt::format("{} write {}", studies::volume_key(volume), write),
      [&] {
        return write ? run_volume(ctx.in(dir + "/volume"), volume)
                     : studies::compute_volume(ctx.in(dir + "/volume"), volume).summary;
      });
  return c;
}

PlaneComparison compare_planes(const std::string& preset, const studies::PlaneSummary& sr,
                               const studies::PlaneSummary& dr) {
  PlaneComparison out{preset};
  const std::size_t n = std::min(sr.node_errors.size(), dr.node_errors.size());
  for (std::size_t i = 0; i < n; ++i) {
    const double e_sr = sr.node_errors[i], e_dr = dr.node_errors[i];
    if (std::isnan(e_sr) || std::isnan(e_dr)) continue;
    ++out.both_feasible;
    if (e_dr > e_sr) {
      ++out.dr_above;
      const core::Vec3 node = sr.grid.node(i);
      out.farthest_dr_above = std::max(out.farthest_dr_above, std::hypot(node.x(), node.y()));
    }
  }
  return out;
}

}  // namespace

Section3Result run_section3(const StudyContext& base, const Section3Settings& settings) {
  validate(base, settings);
  Section3Result result;
  for (const core::Robot& robot : section3_robots(base.robot)) {
    result.configurations.push_back(run_configuration(base, robot, settings));
  }
  for (const char* preset : {"cdpr3", "cdpr4"}) {
    const Section3Configuration* sr = result.find(preset, core::Joint::kSR);
    const Section3Configuration* dr = result.find(preset, core::Joint::kDR);
    if (sr->plane.max_error && dr->plane.max_error) {
      result.plane_comparisons.push_back(compare_planes(preset, sr->plane, dr->plane));
    }
  }
  return result;
}

}  // namespace cdpr::paper
