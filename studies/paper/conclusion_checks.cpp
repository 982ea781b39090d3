#include "studies/paper/conclusion_checks.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "studies/experiments/optimum_study.hpp"
#include "studies/experiments/paper_doe_study.hpp"
#include "studies/experiments/young_study.hpp"

namespace cdpr::studies {

std::vector<ConclusionCheck> check_conclusions(const nlohmann::json& doe, const nlohmann::json& optimum,
                                               const nlohmann::json& young, const std::string& flip_effect) {
  std::map<std::string, double> effect;
  for (const auto& [label, value] : doe["effects"].items()) effect[label] = value.get<double>();
  if (!flip_effect.empty()) {
    if (!effect.count(flip_effect)) {
      throw std::invalid_argument(fmt::format("--flip-effect \"{}\" is not an effect of the plan", flip_effect));
    }
    effect[flip_effect] = -effect[flip_effect];
  }
  auto mag = [&](const char* label) { return std::abs(effect.at(label)); };
  std::vector<ConclusionCheck> checks;
  auto add = [&](std::string name, bool holds, std::string detail) {
    checks.push_back({std::move(name), holds, std::move(detail)});
  };

  // Fig. 16: signs, ordering.
  std::string largest;
  for (const auto& [label, value] : effect) {
    if (largest.empty() || std::abs(value) > std::abs(effect[largest])) largest = label;
  }
  add("|J:r_p| is the largest effect", largest == "J:r_p",
      fmt::format("largest |effect| {} = {:.1f} mm; tolerance: none (exact ordering)", largest, std::abs(effect[largest]) * 1e3));
  // Signs of the strong effects (|effect| > 10 % of the largest), as in the full-resolution run.
  const std::map<std::string, int> expected_sign = {{"J:r_p", -1}, {"J:h", +1}, {"h", +1}, {"h:r_p", -1}};
  for (const auto& [label, sign] : expected_sign) {
    const double v = effect.at(label);
    const bool strong = std::abs(v) > 0.1 * std::abs(effect[largest]);
    add(fmt::format("effect {} is {}", label, sign > 0 ? "positive" : "negative"), strong && v * sign > 0,
        fmt::format("{} = {:+.1f} mm; must have sign {} and exceed 10 % of the largest ({:.1f} mm)", label, v * 1e3,
                    sign > 0 ? "+" : "-", 0.1 * std::abs(effect[largest]) * 1e3));
  }
  add("joint alone is small", mag("J") < mag("J:h") && mag("J") < 0.25 * mag("J:r_p"),
      fmt::format("|J| = {:.1f} mm; must be below |J:h| = {:.1f} mm and 25 % of |J:r_p| = {:.1f} mm", mag("J") * 1e3,
                  mag("J:h") * 1e3, 0.25 * mag("J:r_p") * 1e3));
  const double weakest_second = std::min({mag("J:h"), mag("J:r_p"), mag("h:r_p")});
  add("third order is the weakest interaction", mag("J:h:r_p") < 0.5 * weakest_second,
      fmt::format("|J:h:r_p| = {:.1f} mm; must be below half the weakest second order ({:.1f} mm)",
                  mag("J:h:r_p") * 1e3, 0.5 * weakest_second * 1e3));

  // Fig. 15: the tests. Responses rebuilt from the (possibly flipped) effects, so that a
  // flipped effect shows in every check that depends on it.
  std::map<int, double> index;
  for (const auto& run : doe["runs"]) index[run["test"].get<int>()] = run["index"].get<double>();
  if (!flip_effect.empty()) {
    const double mean = doe["grand_mean"];
    for (const auto& run : doe["runs"]) {
      const int t = run["test"];
      const int j = t >= 5 ? 1 : -1, h = ((t - 1) / 2) % 2 ? 1 : -1, r = (t - 1) % 2 ? 1 : -1;
      const std::map<std::string, int> sign = {{"J", j}, {"h", h}, {"r_p", r}, {"J:h", j * h}, {"J:r_p", j * r},
                                               {"h:r_p", h * r}, {"J:h:r_p", j * h * r}};
      double y = mean;
      for (const auto& [label, s] : sign) y += 0.5 * s * effect.at(label);
      index[t] = y;
    }
  }
  std::vector<int> ranked = {1, 2, 3, 4, 5, 6, 7, 8};
  std::sort(ranked.begin(), ranked.end(), [&](int a, int b) { return index[a] < index[b]; });
  add("tests 1 and 6 are the lowest", std::min(ranked[0], ranked[1]) == 1 && std::max(ranked[0], ranked[1]) == 6,
      fmt::format("lowest tests {} ({:.1f} mm) and {} ({:.1f} mm)", ranked[0], index[ranked[0]] * 1e3, ranked[1],
                  index[ranked[1]] * 1e3));
  add("test 7 is the highest", ranked[7] == 7, fmt::format("highest test {} ({:.1f} mm)", ranked[7], index[ranked[7]] * 1e3));

  // Fig. 17: the lines.
  for (const auto& [name, reference] : {std::pair<std::string, double>{"sr", kFullResolutionSlopeSR},
                                        std::pair<std::string, double>{"dr", kFullResolutionSlopeDR}}) {
    const auto& slope = optimum["lines"][name]["slope"];
    const bool ok = slope.is_number() && std::abs(slope.get<double>() - reference) <= kSlopeTolerance;
    add(fmt::format("slope of D_{} near its full-resolution value", name == "sr" ? "SR" : "DR"), ok,
        fmt::format("{} vs {:.3f} (full resolution); tolerance {:.2f}", slope.is_number() ? fmt::format("{:.3f}", slope.get<double>()) : "none",
                    reference, kSlopeTolerance));
  }
  const double sr_slope = optimum["lines"]["sr"]["slope"].is_number() ? optimum["lines"]["sr"]["slope"].get<double>() : NAN;
  const double dr_slope = optimum["lines"]["dr"]["slope"].is_number() ? optimum["lines"]["dr"]["slope"].get<double>() : NAN;
  add("D_DR is flatter than D_SR", dr_slope < sr_slope, fmt::format("DR {:.3f} < SR {:.3f}", dr_slope, sr_slope));
  const double sr_best = optimum["optima"]["sr"]["index"], dr_best = optimum["optima"]["dr"]["index"];
  add("DR* has the smaller optimal index", dr_best < sr_best,
      fmt::format("DR* {:.2f} mm < SR* {:.2f} mm", dr_best * 1e3, sr_best * 1e3));

  // Fig. 18: robustness to E.
  const double sr_width = young["sr"]["relative_width"], dr_width = young["dr"]["relative_width"];
  add("SR* is less sensitive to E than DR*", sr_width < dr_width,
      fmt::format("relative band width SR* {:.2f} % < DR* {:.2f} %", sr_width * 100, dr_width * 100));
  const double sr_min = young["sr"]["min"], dr_max = young["dr"]["max"];
  add("DR* stays below SR* for every E", dr_max < sr_min,
      fmt::format("DR* max {:.2f} mm < SR* min {:.2f} mm", dr_max * 1e3, sr_min * 1e3));
  return checks;
}

bool run_conclusion_checks(const StudyContext& ctx, const CheckSettings& settings, std::ostream& out) {
  const std::vector<std::string> labels = {"J", "h", "r_p", "J:h", "J:r_p", "h:r_p", "J:h:r_p"};
  if (!settings.flip_effect.empty() &&
      std::find(labels.begin(), labels.end(), settings.flip_effect) == labels.end()) {
    throw std::invalid_argument(fmt::format("--flip-effect \"{}\" is not an effect of the plan (one of {})",
                                            settings.flip_effect, fmt::join(labels, ", ")));
  }
  StudyContext sub = ctx;
  ExperimentSettings doe_settings;
  doe_settings.points = settings.points;
  doe_settings.rw_spacing = settings.rw_spacing;
  sub.out_dir = ctx.out_dir + "/doe";
  const nlohmann::json doe = run_paper_doe_study(sub, doe_settings);
  OptimumSettings optimum_settings;
  optimum_settings.points = settings.points;
  optimum_settings.rw_spacing = settings.rw_spacing;
  optimum_settings.n_rp = optimum_settings.n_h = settings.n_map;
  sub.out_dir = ctx.out_dir + "/optimum";
  const nlohmann::json optimum = run_optimum_study(sub, optimum_settings);
  YoungSettings young_settings;
  young_settings.points = settings.points;
  young_settings.rw_spacing = settings.rw_spacing;
  young_settings.n_e = settings.n_e;
  for (auto [pulley, name] : {std::pair{&young_settings.sr, "sr"}, std::pair{&young_settings.dr, "dr"}}) {
    pulley->lever_arm = optimum["optima"][name]["h"];
    pulley->radius = optimum["optima"][name]["r_p"];
  }
  sub.out_dir = ctx.out_dir + "/young";
  const nlohmann::json young = run_young_study(sub, young_settings);

  const std::vector<ConclusionCheck> checks = check_conclusions(doe, optimum, young, settings.flip_effect);
  bool all = true;
  fmt::print(out, "\nThe paper's conclusions at reduced resolution (N = {}, RW spacing {:g} m){}:\n", settings.points,
             settings.rw_spacing, settings.flip_effect.empty() ? "" : fmt::format(", effect {} flipped on purpose", settings.flip_effect));
  for (const ConclusionCheck& c : checks) {
    fmt::print(out, "  [{}] {}: {}\n", c.holds ? "pass" : "FAIL", c.name, c.detail);
    all = all && c.holds;
  }
  const auto failed = std::count_if(checks.begin(), checks.end(), [](const ConclusionCheck& c) { return !c.holds; });
  fmt::print(out, "{} passed, {} failed\n", checks.size() - static_cast<std::size_t>(failed), failed);
  return all;
}

}  // namespace cdpr::studies
