#include "studies/plane/plane_study.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "core/robot/frame.hpp"

namespace cdpr::studies {

core::GridSpec plane_grid(const StudyContext& ctx, const PlaneSettings& settings) {
  if (settings.n < 2) {
    throw std::invalid_argument(fmt::format("plane grid n = {} must be at least 2", settings.n));
  }
  const core::Frame frame(ctx.robot);
  const core::Vec3& lo = frame.box_min();
  const core::Vec3& hi = frame.box_max();
  const double ceiling = frame.ceiling();
  const double z = settings.z.value_or(0.5 * (lo.z() + ceiling));
  if (!std::isfinite(z) || z < lo.z() || z > ceiling) {
    throw std::invalid_argument(fmt::format(
        "plane z = {} m is outside the frame of robot \"{}\": limits [{}, {}] m", z, ctx.robot.name, lo.z(),
        ceiling));
  }
  ctx.require_memory(fmt::format("plane grid {} x {}", settings.n, settings.n),
                     static_cast<double>(settings.n) * settings.n);
  core::GridSpec grid;
  grid.origin = core::Vec3(lo.x(), lo.y(), z);
  grid.n = {settings.n, settings.n, 1};
  grid.spacing = core::Vec3((hi.x() - lo.x()) / (settings.n - 1), (hi.y() - lo.y()) / (settings.n - 1), 0.0);
  return grid;
}

double distance_to_nearest_pulley(const core::Robot& robot, const Eigen::Vector2d& xy) {
  double d = std::numeric_limits<double>::infinity();
  for (const core::Vec3& a : robot.pulleys) d = std::min(d, std::hypot(xy.x() - a.x(), xy.y() - a.y()));
  return d;
}

namespace {

// Extremes, centre (the node nearest the top-view centroid of the pulleys) and corners.
void aggregate(const core::Robot& robot, const std::vector<PointRecord>& records, PlaneSummary* s) {
  const core::Vec3 centroid = core::Frame(robot).centre();
  double min_error = std::numeric_limits<double>::infinity(), max_error = -min_error;
  double centre_error = std::numeric_limits<double>::quiet_NaN();
  double centre_distance = std::numeric_limits<double>::infinity();
  double corner_sum = 0.0;
  std::size_t corner_count = 0;
  for (const PointRecord& r : records) {
    s->node_errors.push_back(r.feasible() ? r.error : std::numeric_limits<double>::quiet_NaN());
    if (!r.feasible()) continue;
    if (r.error < min_error) min_error = r.error, s->min_at = r.p_des.head<2>();
    if (r.error > max_error) max_error = r.error, s->max_at = r.p_des.head<2>();
    const double dc = std::hypot(r.p_des.x() - centroid.x(), r.p_des.y() - centroid.y());
    if (dc < centre_distance) centre_distance = dc, centre_error = r.error;
    if (distance_to_nearest_pulley(robot, r.p_des.head<2>()) < kCornerRadius) corner_sum += r.error, ++corner_count;
    ++s->chosen_sets[set_label(r)];
  }
  if (s->counts.feasible() > 0) {
    s->min_error = min_error;
    s->max_error = max_error;
    s->centre_error = centre_error;
  }
  if (corner_count > 0) s->corner_error = corner_sum / static_cast<double>(corner_count);
}

}  // namespace

PlaneResult compute_plane(const StudyContext& ctx, const PlaneSettings& settings) {
  PlaneResult result;
  PlaneSummary& s = result.summary;
  s.grid = plane_grid(ctx, settings);
  s.configuration = ctx.configuration();
  s.z = s.grid.origin.z();
  result.records = ctx.evaluate("plane", s.grid.nodes());
  s.counts = count_statuses(result.records);
  aggregate(ctx.robot, result.records, &s);
  s.orientation = orientation_errors(result.records);
  return result;
}

}  // namespace cdpr::studies
