#include "paper/conventions_output.hpp"

#include <fmt/format.h>
#include <fmt/os.h>
#include <fmt/ostream.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>

#include "studies/index/index_output.hpp"
#include "studies/output/gnuplot.hpp"
#include "studies/output/json_output.hpp"

namespace cdpr::paper {

namespace {

nlohmann::json convention_json(const Convention& c) {
  return {{"tension_lower_bound", c.strict ? "positive" : "none"},
          {"tension_check", core::to_string(c.tension_check)},
          {"rw_shape", core::to_string(c.rw_shape)},
          {"winch_z", c.winch_z},
          {"locus", to_string(c.locus)},
          {"physically_sound", c.physically_sound()},
          {"within_contract", c.within_contract()}};
}

nlohmann::json number_json(const HeadlineNumber& x) {
  nlohmann::json out = {{"ours", studies::number_or_null(x.ours)}};
  out["paper"] = x.paper ? nlohmann::json(*x.paper) : nlohmann::json();
  const auto d = x.difference();
  out["difference"] = d && std::isfinite(*d) ? nlohmann::json(*d) : nlohmann::json();
  return out;
}

nlohmann::json row_json(const ConventionRow& row) {
  nlohmann::json numbers = nlohmann::json::object();
  for (const HeadlineNumber& x : row.numbers) numbers[x.name] = number_json(x);
  nlohmann::json failed = nlohmann::json::array();
  for (const ClaimOutcome& c : row.claims) {
    if (!c.holds) failed.push_back(c.name);
  }
  return {{"settings", convention_json(row.convention)},
          {"label", row.convention.label()},
          {"numbers", numbers},
          {"smallest_rw_max_test", row.smallest_rw_max_test},
          {"distance", row.distance},
          {"claims_that_fail", failed},
          {"failure", row.failure.empty() ? nlohmann::json() : nlohmann::json(row.failure)}};
}

}  // namespace

namespace {

// What each choice moves: for every switch and level, the mean distance and the mean of each
// number over the combinations at that level.
struct Switch {
  std::string name;
  std::function<std::string(const Convention&)> level;
};

std::vector<Switch> switches() {
  return {{"tension lower bound", [](const Convention& c) { return std::string(c.strict ? "positive" : "none"); }},
          {"tension check", [](const Convention& c) { return core::to_string(c.tension_check); }},
          {"RW_max shape", [](const Convention& c) { return core::to_string(c.rw_shape); }},
          {"winch height (m)", [](const Convention& c) { return fmt::format("{:g}", c.winch_z); }},
          {"locus of minima", [](const Convention& c) { return to_string(c.locus); }}};
}

nlohmann::json effects_json(const ConventionsResult& result) {
  nlohmann::json out = nlohmann::json::object();
  for (const Switch& s : switches()) {
    std::map<std::string, std::vector<const ConventionRow*>> by_level;
    for (const ConventionRow& row : result.rows) by_level[s.level(row.convention)].push_back(&row);
    for (const auto& [level, rows] : by_level) {
      std::map<std::string, std::pair<double, std::size_t>> sums;  // over the combinations that computed it
      double distance = 0.0;
      for (const ConventionRow* row : rows) {
        distance += row->distance;
        for (const HeadlineNumber& x : row->numbers) {
          if (std::isfinite(x.ours)) sums[x.name].first += x.ours, ++sums[x.name].second;
        }
      }
      nlohmann::json means = nlohmann::json::object();
      for (const auto& [name, sum] : sums) means[name] = sum.first / static_cast<double>(sum.second);
      out[s.name][level] = {{"combinations", rows.size()}, {"mean_distance", distance / static_cast<double>(rows.size())},
                            {"mean_numbers", means}};
    }
  }
  return out;
}

nlohmann::json best_json(const ConventionRow* row) { return row ? row_json(*row) : nlohmann::json(); }

}  // namespace

nlohmann::json conventions_summary_json(const ConventionsResult& result, const ConventionsSettings& s) {
  nlohmann::json combinations = nlohmann::json::array();
  for (std::size_t i = 0; i < result.rows.size(); ++i) {
    nlohmann::json row = row_json(result.rows[i]);
    row["rank"] = i + 1;
    combinations.push_back(row);
  }
  return {{"study", "conventions"},
          {"settings", {{"index", studies::index_settings_json(s.index)}, {"rw_spacing", s.rw_spacing}, {"n_map", s.n_map}, {"n_e", s.n_e},
                        {"plane_n", s.plane_n}, {"path_spacing", s.path_spacing}, {"volume_spacing", s.volume_spacing},
                        {"winch_heights", s.winch_heights}}},
          {"distance", "root mean square over the numbers the paper gives of (ours - paper) / paper, "
                       "or ours - paper where the paper gives 0 (R_V of SR at 0.05 m)"},
          {"combinations", combinations},
          {"best", best_json(result.best())},
          {"best_physically_sound", best_json(result.best(&Convention::physically_sound))},
          {"best_within_contract", best_json(result.best(&Convention::within_contract))},
          {"effects", effects_json(result)},
          {"claims_never_reproduced", result.claims_never_reproduced}};
}

namespace {

void write_csv(const std::string& path, const ConventionsResult& result) {
  auto out = fmt::output_file(path);
  out.print("rank,tension_lower_bound,tension_check,rw_shape,winch_z,locus,physically_sound,within_contract,distance,"
            "smallest_rw_max_test");
  if (!result.rows.empty()) {
    for (const HeadlineNumber& x : result.rows.front().numbers) out.print(",\"{}\",\"{} difference\"", x.name, x.name);
  }
  out.print("\n");
  for (std::size_t i = 0; i < result.rows.size(); ++i) {
    const ConventionRow& r = result.rows[i];
    const Convention& c = r.convention;
    out.print("{},{},{},{},{:g},{},{},{},{:.6g},{}", i + 1, c.strict ? "positive" : "none", core::to_string(c.tension_check),
              core::to_string(c.rw_shape), c.winch_z, to_string(c.locus), c.physically_sound(), c.within_contract(),
              r.distance, r.smallest_rw_max_test);
    for (const HeadlineNumber& x : r.numbers) {
      const auto d = x.difference();
      out.print(",{:.6g},{}", x.ours, d ? fmt::format("{:.6g}", *d) : "");
    }
    out.print("\n");
  }
}

void plot_distances(const std::string& dir, const ConventionsResult& result) {
  {
    auto out = fmt::output_file(dir + "/conventions_distance.dat");
    out.print("# rank distance physically_sound within_contract\n");
    for (std::size_t i = 0; i < result.rows.size(); ++i) {
      const ConventionRow& r = result.rows[i];
      out.print("{} {:.6g} {} {}\n", i + 1, r.distance, r.convention.physically_sound() ? 1 : 0,
                r.convention.within_contract() ? 1 : 0);
    }
  }
  studies::write_figure(dir, "conventions_distance", R"gp(set title "Distance to the paper's numbers, every combination of conventions (ranked)"
set xlabel "rank (1: closest to the paper)"
set ylabel "RMS relative difference (dimensionless)"
set yrange [0:*]
set grid
set style fill solid 0.7 border -1
set boxwidth 0.8
plot "conventions_distance.dat" using 1:($3 == 1 ? $2 : NaN) with boxes lc rgb "dark-green" title "physically sound (tension > 0, solved pose)", \
     "" using 1:($3 == 0 ? $2 : NaN) with boxes lc rgb "gray" title "other"
)gp");
}

}  // namespace

void write_conventions(const studies::StudyContext& ctx, const ConventionsResult& result,
                       const ConventionsSettings& settings) {
  std::filesystem::create_directories(ctx.out_dir);
  write_csv(ctx.out_dir + "/conventions.csv", result);
  studies::write_summary_json(ctx.out_dir, conventions_summary_json(result, settings));
  std::ofstream(ctx.out_dir + "/report.md") << conventions_report_markdown(result, settings);
  plot_distances(ctx.out_dir, result);
  if (ctx.log) {
    if (const ConventionRow* best = result.best(&Convention::physically_sound)) {
      fmt::print(*ctx.log, "best physically sound: {} (distance {:.3f})\n", best->convention.label(), best->distance);
    }
  }
}

}  // namespace cdpr::paper
