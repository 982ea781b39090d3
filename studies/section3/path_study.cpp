#include "studies/section3/path_study.hpp"

#include <fmt/format.h>
#include <fmt/os.h>
#include <fmt/ostream.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "studies/output/gnuplot.hpp"
#include "studies/output/paper_comparison.hpp"
#include "studies/output/records_csv.hpp"
#include "studies/paper_values.hpp"

namespace cdpr::studies {

std::optional<std::pair<core::Vec3, core::Vec3>> paper_path(const std::string& robot) {
  if (robot == "cdpr3") return std::make_pair(core::Vec3(-2.5, -1.44, 0), core::Vec3(1.25, 0.72, 5));
  if (robot == "cdpr4") return std::make_pair(core::Vec3(-2.5, 0, 0), core::Vec3(2.5, 0, 5));
  return std::nullopt;
}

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
  for (std::size_t i = 0; i < records.size(); ++i) {
    if (!records[i].feasible()) {
      if (part.any) break;
      continue;
    }
    if (!part.any) part.first = i;
    part.any = true;
    part.last = i;
  }
  return part;
}

nlohmann::json run_path_study(const StudyContext& ctx, const PathSettings& settings) {
  std::optional<core::Vec3> from = settings.from, to = settings.to;
  if (!from || !to) {
    const auto paper = paper_path(ctx.robot.name);
    if (!paper) {
      throw std::invalid_argument(fmt::format(
          "robot \"{}\" has no default path: give --from X,Y,Z and --to X,Y,Z", ctx.robot.name));
    }
    if (!from) from = paper->first;
    if (!to) to = paper->second;
  }
  std::filesystem::create_directories(ctx.out_dir);
  std::vector<double> s;
  const std::vector<core::Vec3> points = segment_points(*from, *to, settings.spacing, &s);
  const std::vector<PointRecord> records = ctx.evaluate("path", points);
  write_records_csv(ctx.out_dir + "/path.csv", records, "s", s);

  const ReachedPart part = reached_part(records);
  double min_error = std::numeric_limits<double>::quiet_NaN(), max_error = min_error;
  double min_at = min_error, max_at = min_error;
  if (part.any) {
    min_error = std::numeric_limits<double>::infinity();
    max_error = -min_error;
    for (std::size_t i = part.first; i <= part.last; ++i) {
      if (records[i].error < min_error) min_error = records[i].error, min_at = s[i];
      if (records[i].error > max_error) max_error = records[i].error, max_at = s[i];
    }
  }
  const double reached = part.any ? s[part.last] - s[part.first] : 0.0;
  const StatusCounts counts = count_statuses(records);

  nlohmann::json summary = {
      {"study", "path"},
      {"configuration", ctx.configuration()},
      {"from", {from->x(), from->y(), from->z()}},
      {"to", {to->x(), to->y(), to->z()}},
      {"path_length", s.back()},
      {"spacing", s.size() > 1 ? s[1] - s[0] : 0.0},
      {"points", points.size()},
      {"reached_length", reached},
      {"reached_from", part.any ? s[part.first] : 0.0},
      {"min_error", part.any ? nlohmann::json(min_error) : nlohmann::json()},
      {"min_error_at", part.any ? nlohmann::json(min_at) : nlohmann::json()},
      {"max_error", part.any ? nlohmann::json(max_error) : nlohmann::json()},
      {"max_error_at", part.any ? nlohmann::json(max_at) : nlohmann::json()},
      {"statuses", status_counts_json(counts)},
      {"note", "errors over the reached part only: from the first feasible point to the end of "
               "its unbroken feasible run; every point and its status is in path.csv"}};
  if (const auto length = paper::path_length(ctx.robot.name); length && !settings.from && !settings.to) {
    summary["paper"]["path_length"] = beside_paper(s.back(), *length, "paper §3.3.1");
  }
  write_json(ctx.out_dir + "/summary.json", summary);

  write_figure(ctx.out_dir, "path_error", fmt::format(R"gp(set title "{} path error (Fig. 10): ({:g},{:g},{:g}) -> ({:g},{:g},{:g})"
set xlabel "s along the path (m)"
set ylabel "||dp|| (mm)"
set grid
set datafile separator ","
set key top left
set arrow from {:g}, graph 0 to {:g}, graph 1 nohead dashtype 2 lc rgb "red"
plot "path.csv" using 1:(stringcolumn(13) eq "converged" ? $8*1000 : NaN) with lines lw 2 title "feasible", \
     "path.csv" using 1:(stringcolumn(13) ne "converged" ? $8*1000 : NaN) with points pt 7 ps 0.3 lc rgb "gray" title "infeasible (status in path.csv)"
)gp",
      ctx.configuration(), from->x(), from->y(), from->z(), to->x(), to->y(), to->z(),
      part.any ? s[part.last] : 0.0, part.any ? s[part.last] : 0.0));

  if (ctx.log) {
    fmt::print(*ctx.log, "{} path: {} points over {:.3f} m; reached {:.3f} m; error {:.1f} to {:.1f} mm\n",
               ctx.configuration(), points.size(), s.back(), reached, min_error * 1e3, max_error * 1e3);
  }
  return summary;
}

}  // namespace cdpr::studies
