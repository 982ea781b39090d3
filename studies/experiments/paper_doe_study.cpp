#include "studies/experiments/paper_doe_study.hpp"

#include <fmt/format.h>
#include <fmt/os.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "studies/output/gnuplot.hpp"
#include "studies/output/paper_comparison.hpp"

namespace cdpr::studies {

core::Robot paper_cdpr4(const core::Robot& base, const core::PulleyDesign& pulley) {
  core::Robot robot = core::preset_robot("cdpr4");
  robot.cable = base.cable;
  robot.platform_mass = base.platform_mass;
  robot.gravity = base.gravity;
  robot.pulley = pulley;
  core::validate(robot);
  return robot;
}

PlanIndexPoints plan_index_points(const StudyContext& ctx, double rw_spacing, std::size_t points) {
  ExperimentResult plan;
  common_workspace(ctx, paper_experiment(ctx.robot), rw_spacing, &plan);
  return {plan.rw_c, index_grid(plan.rw_c, points).nodes(), box_key(plan.rw_c, points)};
}

RobotExperiment paper_experiment(const core::Robot& base) {
  std::vector<doe::Factor> factors = {doe::Factor::categorical("J", {"sr", "dr"}),
                                      doe::Factor::numeric("h", {0.100, 0.150}),
                                      doe::Factor::numeric("r_p", {0.035, 0.098})};
  RobotExperiment experiment{doe::FractionalPlan(std::move(factors)), {}, {}};
  experiment.run_name = [](std::size_t run) { return fmt::format("test {}", paper_test_number(run)); };
  experiment.configure = [base](const doe::FactorialPlan& plan, std::size_t run) {
    return paper_cdpr4(base, {core::parse_joint(plan.label(run, 0)), plan.value(run, 1), plan.value(run, 2)});
  };
  return experiment;
}

int paper_test_number(std::size_t standard_run) {
  const int j = static_cast<int>(standard_run & 1u), h = static_cast<int>((standard_run >> 1) & 1u),
            r = static_cast<int>((standard_run >> 2) & 1u);
  return 1 + 4 * j + 2 * h + r;
}

nlohmann::json run_paper_doe_study(const StudyContext& ctx, const ExperimentSettings& settings) {
  std::filesystem::create_directories(ctx.out_dir);
  const RobotExperiment experiment = paper_experiment(ctx.robot);
  const ExperimentResult result = run_robot_experiment(ctx, experiment, settings);
  nlohmann::json summary = experiment_json(experiment, result);
  summary["study"] = "doe";
  summary["robot"] = "cdpr4";

  // Runs in Table 2 order.
  std::vector<std::pair<int, std::size_t>> order;
  for (std::size_t run = 0; run < result.runs.size(); ++run) order.emplace_back(paper_test_number(run), run);
  std::sort(order.begin(), order.end());
  nlohmann::json by_test = nlohmann::json::array();
  std::array<double, 9> index{};
  std::size_t smallest_rw = 0;
  for (const auto& [test, run] : order) {
    const RunResult& r = result.runs[run];
    index[test] = r.index;
    by_test.push_back({{"test", test},
                       {"joint", core::to_string(r.robot.pulley.joint)},
                       {"h", r.robot.pulley.lever_arm},
                       {"r_p", r.robot.pulley.radius},
                       {"index", r.index},
                       {"averaged_points", r.feasible},
                       {"statuses", status_counts_json(r.counts)},
                       {"rw_max", box_json(r.rw_max)}});
    if (r.rw_max->volume() < result.runs[smallest_rw].rw_max->volume()) smallest_rw = run;
  }
  summary["runs"] = by_test;
  summary["paper"] = {
      {"rw_c_volume", beside_paper(result.rw_c.volume(), 80.31, "paper §4.2.1")},
      {"test_1_index", beside_paper(index[1], 0.05, "paper Fig. 15 (about 0.05 m)")},
      {"test_7_index", beside_paper(index[7], 0.29, "paper Fig. 15 (about 0.29 m)")},
      {"smallest_rw_max_test", {{"ours", paper_test_number(smallest_rw)}, {"paper", 6}}}};

  // The paper's qualitative results (§4.2.2-4.2.3).
  std::vector<int> ranked = {1, 2, 3, 4, 5, 6, 7, 8};
  std::sort(ranked.begin(), ranked.end(), [&](int a, int b) { return index[a] < index[b]; });
  const auto& effects = summary["effects"];
  auto magnitude = [&](const char* label) { return std::abs(effects[label].get<double>()); };
  std::string largest;
  double largest_value = -1;
  for (const auto& [label, value] : effects.items()) {
    if (std::abs(value.get<double>()) > largest_value) largest_value = std::abs(value.get<double>()), largest = label;
  }
  const double smallest_second = std::min({magnitude("J:h"), magnitude("J:r_p"), magnitude("h:r_p")});
  nlohmann::json checks = nlohmann::json::array();
  checks.push_back(paper_check("tests 1 and 6 lowest", (ranked[0] == 1 || ranked[0] == 6) && (ranked[1] == 1 || ranked[1] == 6),
                         fmt::format("lowest: test {} ({:.1f} mm), test {} ({:.1f} mm)", ranked[0],
                                     index[ranked[0]] * 1e3, ranked[1], index[ranked[1]] * 1e3)));
  checks.push_back(paper_check("test 7 highest", ranked[7] == 7,
                         fmt::format("highest: test {} ({:.1f} mm)", ranked[7], index[ranked[7]] * 1e3)));
  checks.push_back(paper_check("test 2 the worst SR", std::max({index[1], index[3], index[4]}) < index[2],
                         fmt::format("SR tests 1-4: {:.1f}, {:.1f}, {:.1f}, {:.1f} mm", index[1] * 1e3,
                                     index[2] * 1e3, index[3] * 1e3, index[4] * 1e3)));
  checks.push_back(paper_check("|J:r_p| the largest effect", largest == "J:r_p",
                         fmt::format("largest |effect|: {} = {:.1f} mm", largest, largest_value * 1e3)));
  checks.push_back(paper_check("J alone small", magnitude("J") < magnitude("J:r_p") && magnitude("J") < magnitude("J:h"),
                         fmt::format("|J| = {:.1f} mm, |J:h| = {:.1f} mm, |J:r_p| = {:.1f} mm", magnitude("J") * 1e3,
                                     magnitude("J:h") * 1e3, magnitude("J:r_p") * 1e3)));
  checks.push_back(paper_check("third order weakest interaction", magnitude("J:h:r_p") < smallest_second,
                         fmt::format("|J:h:r_p| = {:.1f} mm, smallest second order {:.1f} mm",
                                     magnitude("J:h:r_p") * 1e3, smallest_second * 1e3)));
  checks.push_back(paper_check("RW_C is the RW_max of test 6", paper_test_number(smallest_rw) == 6 &&
                             std::abs(result.runs[smallest_rw].rw_max->volume() - result.rw_c.volume()) < 1e-9,
                         fmt::format("smallest RW_max: test {} ({:.2f} m^3); RW_C {:.2f} m^3",
                                     paper_test_number(smallest_rw), result.runs[smallest_rw].rw_max->volume(),
                                     result.rw_c.volume())));
  summary["checks"] = checks;
  write_json(ctx.out_dir + "/summary.json", summary);

  {
    auto out = fmt::output_file(ctx.out_dir + "/fig15_responses.dat");
    out.print("# test index_mm paper_mm (Fig. 15 gives tests 1 and 7 only)\n");
    for (int t = 1; t <= 8; ++t) {
      out.print("{} {:.6g} {}\n", t, index[t] * 1e3, t == 1 ? "50" : t == 7 ? "290" : "NaN");
    }
    auto effects_out = fmt::output_file(ctx.out_dir + "/fig16_effects.dat");
    effects_out.print("# effect value_mm\n");
    for (const auto& e : result.effects.effects) effects_out.print("\"{}\" {:.6g}\n", e.label, e.value * 1e3);
  }
  write_figure(ctx.out_dir, "fig15_responses", R"gp(set title "Global index of the eight tests (Fig. 15, Table 2)"
set style fill solid 0.7 border -1
set boxwidth 0.6
set xlabel "test"
set ylabel "mean ||dp|| in RW_C (mm)"
set xrange [0.3:8.7]
set yrange [0:*]
set key top left
set xtics 1
set grid ytics
plot "fig15_responses.dat" using 1:2 with boxes title "ours", "" using 1:2:(sprintf("%.1f", $2)) with labels offset 0,1 notitle, \
     "" using 1:3 with points pt 7 ps 1.5 lc rgb "red" title "paper (about)"
)gp");
  write_figure(ctx.out_dir, "fig16_effects", R"gp(set title "Effects and interactions (Fig. 16): mean at +1 minus mean at -1"
set style fill solid 0.7 border -1
set boxwidth 0.6
set ylabel "effect on the global index (mm)"
set grid ytics
set xzeroaxis
plot "fig16_effects.dat" using 0:2:xtic(1) with boxes notitle
)gp");
  if (ctx.log) {
    fmt::print(*ctx.log, "RW_C {:.2f} m^3 (paper 80.31); effects (mm):", result.rw_c.volume());
    for (const auto& e : result.effects.effects) fmt::print(*ctx.log, " {} {:+.1f}", e.label, e.value * 1e3);
    fmt::print(*ctx.log, "\n");
    for (const auto& c : checks) {
      fmt::print(*ctx.log, "[{}] {}: {}\n", c["holds"].get<bool>() ? "holds" : "DOES NOT HOLD",
                 c["check"].get<std::string>(), c["detail"].get<std::string>());
    }
  }
  return summary;
}

}  // namespace cdpr::studies
