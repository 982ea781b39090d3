#include "paper/doe_output.hpp"

#include <fmt/format.h>
#include <fmt/os.h>
#include <fmt/ostream.h>

#include <filesystem>

#include "doe/lenth.hpp"
#include "paper/claims_output.hpp"
#include "paper/comparison_output.hpp"
#include "paper/paper_values.hpp"
#include "studies/experiment/experiment_output.hpp"
#include "studies/index/index_output.hpp"
#include "studies/output/gnuplot.hpp"
#include "studies/output/json_output.hpp"
#include "studies/output/pareto_chart.hpp"

namespace cdpr::paper {

nlohmann::json doe_summary_json(const DoeResult& result, const std::vector<TestedClaim>& claims) {
  nlohmann::json summary = studies::experiment_json(result.experiment, result.runs);
  summary["study"] = "doe";
  summary["robot"] = "cdpr4";
  nlohmann::json by_test = nlohmann::json::array();
  for (const PlanTest& t : result.tests) {
    nlohmann::json entry = {{"test", t.test},
                            {"joint", core::to_string(t.robot.pulley.joint)},
                            {"h", t.robot.pulley.lever_arm},
                            {"r_p", t.robot.pulley.radius}};
    studies::add_index_json(t.measured, &entry);
    entry["index"] = t.index;  // rebuilt by --flip-effect
    entry["rw_max"] = studies::box_json(t.rw_max);
    by_test.push_back(entry);
  }
  summary["runs"] = by_test;
  const DoeBesidePaper paper = doe_beside_paper(result);
  summary["paper"] = {{"rw_c_volume", beside_paper(paper.rw_c_volume)},
                      {"test_1_index", beside_paper(paper.test_1_index)},
                      {"test_7_index", beside_paper(paper.test_7_index)},
                      {"smallest_rw_max_test", {{"ours", result.smallest_rw_max_test}, {"paper", table().smallest_rw_max_test}}}};
  summary["checks"] = checks_json(claims);
  return summary;
}

namespace {

void write_data(const std::string& dir, const DoeResult& result) {
  auto out = fmt::output_file(dir + "/fig15_responses.dat");
  out.print("# test index_mm paper_mm (Fig. 15 gives tests 1 and 7 only)\n");
  const PaperTable& paper = table();
  for (const PlanTest& t : result.tests) {
    const std::string reported = t.test == 1 ? fmt::format("{:g}", paper.test_1_index * 1e3)
                                 : t.test == 7 ? fmt::format("{:g}", paper.test_7_index * 1e3)
                                               : "NaN";
    out.print("{} {:.6g} {}\n", t.test, t.index * 1e3, reported);
  }
}

void plot_doe(const std::string& dir, const DoeResult& result) {
  studies::write_figure(dir, "fig15_responses", R"gp(set title "Global index of the eight tests (Fig. 15, Table 2)"
set style fill solid 0.7 border -1
set boxwidth 0.6
set xlabel "test (Table 2: 1-4 SR, 5-8 DR)"
set ylabel "mean ||dp|| in RW_C (mm)"
set xrange [0.3:8.7]
set yrange [0:*]
set xtics 1
set grid ytics
plot "fig15_responses.dat" using 1:2 with boxes title "ours", "" using 1:2:(sprintf("%.1f", $2)) with labels offset 0,1 notitle, \
     "" using 1:3 with points pt 7 ps 1.5 lc rgb "red" title "paper (about)"
)gp");
  // The Lenth margins of summary.json's "lenth" (experiment_json), on the same effects.
  studies::write_pareto_chart(dir, {"fig16_effects", "Effects on the global index (Fig. 16): mean at +1 minus mean at -1",
                                    "the global index (mm)", 1e3},
                              result.runs.effects, doe::lenth_analysis(result.runs.effects.values()));
}

}  // namespace

void write_doe(const studies::StudyContext& ctx, const DoeResult& result, const nlohmann::json& summary,
               const std::vector<TestedClaim>& claims) {
  std::filesystem::create_directories(ctx.out_dir);
  ctx.timed("doe summary.json and data (files)", [&] {
    studies::write_summary_json(ctx.out_dir, summary);
    write_data(ctx.out_dir, result);
  });
  ctx.timed("doe figures (data and scripts)", [&] { plot_doe(ctx.out_dir, result); });
  if (!ctx.log) return;
  fmt::print(*ctx.log, "RW_C {:.2f} m^3 (paper {:g}); effects (mm):", result.runs.rw_c.volume(), table().rw_c_volume);
  for (const auto& e : result.runs.effects.effects) fmt::print(*ctx.log, " {} {:+.1f}", e.label, e.value * 1e3);
  fmt::print(*ctx.log, "\n");
  log_claims(*ctx.log, claims);
}

}  // namespace cdpr::paper
