#include "studies/plan/responses/pose_list.hpp"

#include "core/robot/frame.hpp"
#include "studies/plan/plan_section.hpp"
#include "studies/plan/responses/response_context.hpp"

namespace cdpr::studies {

std::vector<core::Vec3> read_poses(const Section& s) {
  const toml::node& points = s.require("points");
  const toml::array* a = points.as_array();
  if (!a || a->empty()) fail(s.source(), points, s.key("points"), "must be a list of poses [[x, y, z], ...]");
  std::vector<core::Vec3> poses;
  for (const toml::node& p : *a) poses.push_back(s.as_point(p, s.key("points")));
  return poses;
}

void require_poses_inside(const std::vector<core::Vec3>& poses, const ResponseCheck& check) {
  const core::Frame frame(check.ctx.robot);
  for (const core::Vec3& p : poses) check_as(check.what, [&] { frame.require(p); });
}

}  // namespace cdpr::studies
