#include "studies/path/path_study.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>


namespace cdpr::studies {

std::vector<core::Vec3> segment_points(const core::Vec3& from, const core::Vec3& to,
                                       double spacing, std::vector<double>* arc_lengths) {
  if (!(spacing > 0.0) || !std::isfinite(spacing)) {
    throw std::invalid_argument(fmt::format("path spacing = {} m must be > 0", spacing));
  }
  const double length = (to - from).norm();
  if (!(length > 0.0)) {
    throw std::invalid_argument("path --from and --to are the same point: the path is empty");
  }
  const int intervals = static_cast<int>(std::ceil(length / spacing - 1e-9));
  std::vector<core::Vec3> points;
  for (int i = 0; i <= intervals; ++i) {
    const double t = static_cast<double>(i) / intervals;
    points.push_back(from + t * (to - from));
    if (arc_lengths) arc_lengths->push_back(t * length);
  }
  return points;
}

ReachedPart reached_part(const std::vector<PointRecord>& records) {
  ReachedPart part;
  for (std::size_t i = 0; i < records.size();) {
    if (!records[i].feasible()) {
      ++i;
      continue;
    }
    std::size_t last = i;
    while (last + 1 < records.size() && records[last + 1].feasible()) ++last;
    ++part.runs;
    if (!part.any || last - i > part.last - part.first) part.first = i, part.last = last, part.any = true;
    i = last + 1;
  }
  return part;
}

void validate(const StudyContext& ctx, const PathSettings& settings) {
  if (!(settings.spacing > 0.0) || !std::isfinite(settings.spacing)) {
    throw std::invalid_argument(fmt::format("path spacing = {} m must be > 0", settings.spacing));
  }
  if (!settings.from.allFinite() || !settings.to.allFinite()) {
    throw std::invalid_argument("path --from and --to must be finite points");
  }
  const double length = (settings.to - settings.from).norm();
  if (!(length > 0.0)) {
    throw std::invalid_argument("path --from and --to are the same point: the path is empty");
  }
  ctx.require_memory(fmt::format("path of {} m at {} m spacing", length, settings.spacing),
                     std::ceil(length / settings.spacing) + 1);
}

namespace {

// Smallest and largest error over the reached part, and where along the path.
void error_range(const PathResult& result, const ReachedPart& part, PathSummary* summary) {
  double min_error = std::numeric_limits<double>::infinity(), max_error = -min_error;
  double min_at = 0.0, max_at = 0.0;
  for (std::size_t i = part.first; i <= part.last; ++i) {
    const double e = result.records[i].error;
    if (e < min_error) min_error = e, min_at = result.s[i];
    if (e > max_error) max_error = e, max_at = result.s[i];
  }
  summary->min_error = min_error;
  summary->min_error_at = min_at;
  summary->max_error = max_error;
  summary->max_error_at = max_at;
}

}  // namespace

PathResult compute_path(const StudyContext& ctx, const PathSettings& settings) {
  validate(ctx, settings);
  PathResult result;
  const std::vector<core::Vec3> points = segment_points(settings.from, settings.to, settings.spacing, &result.s);
  result.records = ctx.evaluate("path", points);
  PathSummary& summary = result.summary;
  summary.configuration = ctx.configuration();
  summary.from = settings.from;
  summary.to = settings.to;
  summary.path_length = result.s.back();
  summary.spacing = result.s.size() > 1 ? result.s[1] - result.s[0] : 0.0;
  summary.points = points.size();
  summary.counts = count_statuses(result.records);
  const ReachedPart part = reached_part(result.records);
  summary.feasible_runs = part.runs;
  if (part.any) {
    summary.reached_length = result.s[part.last] - result.s[part.first];
    summary.reached_from = result.s[part.first];
    error_range(result, part, &summary);
    summary.orientation = orientation_errors(result.records, part.first, part.last + 1);
  }
  return result;
}

}  // namespace cdpr::studies
