#include "studies/experiment/experiment_output.hpp"

#include <algorithm>
#include <cmath>

#include "doe/lenth.hpp"
#include "studies/index/index_output.hpp"
#include "studies/output/json_output.hpp"

namespace cdpr::studies {

namespace {

// A rigid platform's orientation index (rad): its grand mean and effects beside the position's.
void add_orientation_effects(const doe::EffectTable& effects, nlohmann::json* out) {
  (*out)["orientation_grand_mean"] = effects.grand_mean;
  (*out)["orientation_effects"] = nlohmann::json::object();
  for (const doe::EffectEstimate& e : effects.effects) (*out)["orientation_effects"][e.label] = e.value;
  const doe::LenthResult lenth = doe::lenth_analysis(effects.values());
  (*out)["orientation_lenth"] = {{"pse", lenth.pse}, {"me", lenth.me}, {"sme", lenth.sme}};
}

}  // namespace

nlohmann::json experiment_json(const RobotExperiment& experiment, const ExperimentResult& result) {
  nlohmann::json out;
  out["rw_c"] = box_json(result.rw_c);
  out["index_settings"] = index_settings_json(result.index_settings, result.every_cable);
  out["index_points"] = index_points(result.index_settings, result.every_cable);
  out["effect_definition"] = doe::kEffectDefinition;
  out["grand_mean"] = result.effects.grand_mean;
  out["effects"] = nlohmann::json::object();
  double max_gap = 0.0;
  for (std::size_t e = 0; e < result.effects.effects.size(); ++e) {
    out["effects"][result.effects.effects[e].label] = result.effects.effects[e].value;
    max_gap = std::max(max_gap, std::abs(result.effects.effects[e].value - result.least_squares.effects[e].value));
  }
  out["yates_vs_least_squares_max_difference"] = max_gap;
  const doe::LenthResult lenth = doe::lenth_analysis(result.effects.values());
  out["lenth"] = {{"pse", lenth.pse}, {"me", lenth.me}, {"sme", lenth.sme}};
  const doe::FactorialPlan& plan = experiment.plan.plan();
  out["runs"] = nlohmann::json::array();
  for (std::size_t run = 0; run < result.runs.size(); ++run) {
    nlohmann::json levels = nlohmann::json::object();
    for (std::size_t f = 0; f < plan.factor_count(); ++f) {
      const doe::Factor& factor = plan.factors()[f];
      levels[factor.name()] = factor.is_numeric() ? nlohmann::json(plan.value(run, f))
                                                  : nlohmann::json(plan.label(run, f));
    }
    const RunResult& r = result.runs[run];
    nlohmann::json entry = {{"standard_order", run + 1}, {"levels", levels}};
    add_index_json(r.index, &entry);
    if (result.orientation_effects) entry["orientation_index"] = number_or_null(r.index.orientation_index);
    entry["rw_max"] = box_json(r.rw_max);
    out["runs"].push_back(entry);
  }
  if (result.orientation_effects) add_orientation_effects(*result.orientation_effects, &out);
  return out;
}

}  // namespace cdpr::studies
