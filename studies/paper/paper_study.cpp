#include "studies/paper/paper_study.hpp"

#include <fmt/format.h>
#include <fmt/os.h>
#include <fmt/ostream.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "studies/experiments/optimum_study.hpp"
#include "studies/experiments/paper_doe_study.hpp"
#include "studies/experiments/young_study.hpp"
#include "studies/output/paper_comparison.hpp"
#include "studies/paper/conclusion_checks.hpp"
#include "studies/paper/paper_report.hpp"
#include "studies/section3/section3_study.hpp"

namespace cdpr::studies {

nlohmann::json run_paper_study(const StudyContext& ctx, const PaperStudySettings& settings) {
  const auto start = std::chrono::steady_clock::now();
  std::filesystem::create_directories(ctx.out_dir);
  const std::size_t points = settings.quick ? 8000 : 250000;
  const double rw_spacing = settings.quick ? 0.1 : 0.05;
  StudyContext sub = ctx;
  nlohmann::json summary = {{"study", "paper"},
                            {"settings", {{"quick", settings.quick}, {"points", points}, {"rw_spacing", rw_spacing}}}};

  Section3Settings section3;
  if (settings.quick) section3.volume.spacing = 0.1;
  section3.volume.write_csv = settings.volume_csv;
  sub.out_dir = ctx.out_dir + "/section3";
  summary["section3"] = run_section3_study(sub, section3);

  ExperimentSettings doe;
  doe.points = points;
  doe.rw_spacing = rw_spacing;
  sub.out_dir = ctx.out_dir + "/doe";
  summary["doe"] = run_paper_doe_study(sub, doe);

  OptimumSettings optimum;
  optimum.points = points;
  optimum.rw_spacing = rw_spacing;
  sub.out_dir = ctx.out_dir + "/optimum";
  summary["optimum"] = run_optimum_study(sub, optimum);

  YoungSettings young;
  young.points = points;
  young.rw_spacing = rw_spacing;
  for (auto [pulley, name] : {std::pair{&young.sr, "sr"}, std::pair{&young.dr, "dr"}}) {
    pulley->lever_arm = summary["optimum"]["optima"][name]["h"];
    pulley->radius = summary["optimum"]["optima"][name]["r_p"];
  }
  sub.out_dir = ctx.out_dir + "/young";
  summary["young"] = run_young_study(sub, young);

  nlohmann::json checks = nlohmann::json::array();
  for (const ConclusionCheck& c : check_conclusions(summary["doe"], summary["optimum"], summary["young"])) {
    checks.push_back(paper_check(c.name, c.holds, c.detail));
  }
  summary["conclusions"] = checks;
  summary["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_json(ctx.out_dir + "/summary.json", summary);
  std::ofstream(ctx.out_dir + "/report.md") << paper_report_markdown(summary);
  if (ctx.log) {
    fmt::print(*ctx.log, "paper study done in {:.0f} s: {}/report.md\n", summary["seconds"].get<double>(), ctx.out_dir);
  }
  return summary;
}

}  // namespace cdpr::studies
