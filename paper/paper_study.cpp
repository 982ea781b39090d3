#include "paper/paper_study.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "paper/claims.hpp"
#include "paper/claims_output.hpp"
#include "paper/doe_output.hpp"
#include "paper/optimum_output.hpp"
#include "paper/report.hpp"
#include "paper/section3_output.hpp"
#include "paper/young_output.hpp"
#include "studies/index/index_output.hpp"
#include "studies/output/json_output.hpp"
#include "studies/output/view_output.hpp"

namespace cdpr::paper {

using studies::StudyContext;

Section3Result run_and_write_section3(const StudyContext& ctx, const Section3Settings& settings) {
  Section3Result result = run_section3(ctx, settings);
  const std::vector<TestedClaim> claims = test_claims({&result, nullptr, nullptr, nullptr}, ClaimScope::kSection3);
  write_section3(ctx, result, section3_summary_json(result, claims), claims);
  return result;
}

DoeResult run_and_write_doe(const StudyContext& ctx, const studies::ExperimentSettings& settings) {
  DoeResult result = run_paper_doe(ctx, settings);
  const std::vector<TestedClaim> claims = test_claims({nullptr, &result, nullptr, nullptr}, ClaimScope::kDoe);
  write_doe(ctx, result, doe_summary_json(result, claims), claims);
  return result;
}

OptimumResult run_and_write_optimum(const StudyContext& ctx, const OptimumSettings& settings) {
  OptimumResult result = run_optimum(ctx, settings);
  write_optimum(ctx, result, settings, optimum_summary_json(result));
  return result;
}

YoungResult run_and_write_young(const StudyContext& ctx, const YoungSettings& settings) {
  YoungResult result = run_young(ctx, settings);
  write_young(ctx, result, settings, young_summary_json(result));
  return result;
}

PaperResolution paper_resolution(const PaperStudySettings& settings) {
  studies::IndexSettings index = settings.index;
  index.points = settings.points > 0 ? settings.points : settings.quick ? 8000 : 250000;
  return {index, {settings.quick ? 0.1 : 0.05, settings.rw_shape, settings.rw_search}};
}

Section3Settings section3_settings(const PaperStudySettings& settings) {
  Section3Settings section3;
  if (settings.quick) section3.volume.spacing = 0.1;
  section3.volume.write_csv = settings.volume_csv;
  section3.volume.rule = settings.volume_rule;
  return section3;
}

OptimumSettings optimum_settings(const PaperResolution& resolution, Locus locus) {
  OptimumSettings optimum;
  optimum.locus = locus;
  optimum.index = resolution.index;
  optimum.rw_max = resolution.rw_max;
  return optimum;
}

YoungSettings young_settings(const PaperResolution& resolution, const OptimumResult& optimum) {
  YoungSettings young;
  young.index = resolution.index;
  young.rw_max = resolution.rw_max;
  for (core::PulleyDesign* pulley : {&young.sr, &young.dr}) {
    const OptimumCandidate& best = optimum.of(pulley->joint).best;
    pulley->lever_arm = best.h;
    pulley->radius = best.r_p;
  }
  return young;
}

void validate(const StudyContext& ctx, const PaperStudySettings& settings) {
  const PaperResolution resolution = paper_resolution(settings);
  validate(ctx, section3_settings(settings));
  studies::validate(ctx, resolution);
  validate(ctx, optimum_settings(resolution, settings.locus));
}

nlohmann::json run_paper_study(const StudyContext& ctx, const PaperStudySettings& settings) {
  validate(ctx, settings);
  const auto start = std::chrono::steady_clock::now();
  std::filesystem::create_directories(ctx.out_dir);
  const PaperResolution resolution = paper_resolution(settings);
  const Section3Result section3 = ctx.timed("§3: paths, planes, volumes, with their files and figures", [&] {
    return run_and_write_section3(ctx.in(ctx.out_dir + "/section3"), section3_settings(settings));
  });
  const DoeResult doe = ctx.timed("§4.1-4.2: the 2^3 plan, with its files and figures",
                                  [&] { return run_and_write_doe(ctx.in(ctx.out_dir + "/doe"), resolution); });
  const OptimumResult optimum = ctx.timed("§4.3: the (r_p, h) maps and the optima, with their files and figures", [&] {
    return run_and_write_optimum(ctx.in(ctx.out_dir + "/optimum"), optimum_settings(resolution, settings.locus));
  });
  const YoungResult young = ctx.timed("§5: the Young's-modulus bands, with their files and figures", [&] {
    return run_and_write_young(ctx.in(ctx.out_dir + "/young"), young_settings(resolution, optimum));
  });

  const PaperResults results{&section3, &doe, &optimum, &young};
  const std::vector<TestedClaim> claims = test_all_claims(results);
  nlohmann::json summary = {{"study", "paper"},
                            {"settings", {{"quick", settings.quick}, {"index", studies::index_settings_json(resolution.index)},
                                          {"rw_spacing", resolution.rw_max.spacing},
                                          {"rw_shape", core::to_string(resolution.rw_max.shape)},
                                          {"locus", to_string(settings.locus)},
                                          {"strict", ctx.options.model.strict},
                                          {"tension_check", core::to_string(ctx.options.model.tension_check)}}}};
  summary["section3"] = section3_summary_json(section3, of_scope(claims, ClaimScope::kSection3));
  summary["doe"] = doe_summary_json(doe, of_scope(claims, ClaimScope::kDoe));
  summary["optimum"] = optimum_summary_json(optimum);
  summary["young"] = young_summary_json(young);
  summary["claims"] = claims_json(claims);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  summary["seconds"] = seconds;
  studies::write_summary_json(ctx.out_dir, summary);
  ctx.timed("report.md", [&] {
    std::ofstream(ctx.out_dir + "/report.md") << paper_report_markdown({results, resolution, settings.quick, claims, seconds});
  });
  // The robot in 3-D beside the report: CDPR4 with the paper's SR pulleys at the centre of its
  // z = 2.5 m plane, that plane's errors and the plan's RW_C.
  core::Robot cdpr4 = core::preset_robot("cdpr4");
  cdpr4.pulley = {core::Joint::kSR, 0.100, 0.0665};
  ctx.timed("view.html", [&] {
    studies::write_view(ctx.out_dir + "/view.html", core::EquilibriumModel(cdpr4, ctx.options), core::Vec3(0.0, 0.0, 2.5),
                        ctx.out_dir + "/section3/cdpr4_sr/plane/plane.csv", ctx.out_dir + "/doe");
  });
  if (ctx.log) fmt::print(*ctx.log, "paper study done in {:.0f} s: {}/report.md\n", seconds, ctx.out_dir);
  return summary;
}

}  // namespace cdpr::paper
