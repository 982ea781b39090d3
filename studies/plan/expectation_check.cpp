#include "studies/plan/expectation_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "studies/plan/surface_output.hpp"

namespace cdpr::studies {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

[[noreturn]] void refuse(const PlanExpectation& e, const std::string& why) {
  throw std::invalid_argument(fmt::format("{}: expect: {}", e.where.empty() ? "plan" : e.where, why));
}

// The index of the response value an expectation checks.
std::size_t value_index(const PlanExpectation& e, const std::vector<std::string>& names) {
  if (e.response.empty()) {
    if (names.size() == 1) return 0;
    refuse(e, fmt::format("response: missing: the plan has {} values ({})", names.size(), fmt::join(names, ", ")));
  }
  const auto it = std::find(names.begin(), names.end(), e.response);
  if (it == names.end()) refuse(e, fmt::format("response \"{}\" is not one of {}", e.response, fmt::join(names, ", ")));
  return static_cast<std::size_t>(it - names.begin());
}

std::size_t factor_index(const Plan& plan, const std::string& name) {
  for (std::size_t f = 0; f < plan.factors.size(); ++f) {
    if (plan.factors[f].name == name) return f;
  }
  std::vector<std::string> names;
  for (const PlanFactor& f : plan.factors) names.push_back(f.name);
  throw std::invalid_argument(fmt::format("\"{}\" is not a factor of the plan ({})", name, fmt::join(names, ", ")));
}

doe::EffectMask effect_mask(const Plan& plan, const std::string& effect) {
  doe::EffectMask mask = 0;
  std::stringstream words(effect);
  std::string name;
  while (std::getline(words, name, ':')) {
    const doe::EffectMask bit = doe::EffectMask{1} << factor_index(plan, name);
    if (mask & bit) throw std::invalid_argument(fmt::format("\"{}\" names factor {} twice", effect, name));
    mask |= bit;
  }
  if (mask == 0 || effect.back() == ':') throw std::invalid_argument(fmt::format("\"{}\" is not an effect such as \"J:r_p\"", effect));
  return mask;
}

// The effects an expectation names.
std::vector<std::string> named_effects(const PlanExpectation& e) {
  switch (e.kind) {
    case ExpectationKind::kEffectOrder: return e.order;
    case ExpectationKind::kEffectBounds:
      if (!e.ratio_to.empty()) return {e.effect, e.ratio_to};
      return {e.effect};
    case ExpectationKind::kEffectSign:
    case ExpectationKind::kLargestEffect:
    case ExpectationKind::kSignificance: return {e.effect};
    case ExpectationKind::kResponseBounds:
    case ExpectationKind::kSobolBounds:
    case ExpectationKind::kBestRuns:
    case ExpectationKind::kOptimum: return {};
  }
  return {};
}

// The design estimates `effect`: the leader of its alias chain, or a main effect of a screening design.
void require_estimable(const PlanExpectation& e, const Plan& plan, const DesignTable& table, const std::string& effect) {
  const doe::EffectMask mask = effect_mask(plan, effect);
  if (table.screening) {
    if (doe::effect_order(mask) != 1) refuse(e, fmt::format("{}: a Plackett-Burman design estimates main effects only", effect));
    return;
  }
  if (plan.design.surface()) {
    refuse(e, fmt::format("{}: a {} design fits a second-order model, not effects: expect its optimum (optimum_at)", effect,
                          to_string(plan.design.type)));
  }
  if (!table.two_level) {
    refuse(e, fmt::format("{}: a {} design of these factors has no effects (not every factor has two levels); "
                          "check its ANOVA terms with significant = \"anova\"", effect, to_string(plan.design.type)));
  }
  for (const doe::AliasChain& chain : table.two_level->alias_chains()) {
    for (std::size_t w = 0; w < chain.words.size(); ++w) {
      if (chain.words[w].mask != mask) continue;
      if (w == 0) return;
      refuse(e, fmt::format("{} is aliased in this design ({}): expect its chain's leader, {}", table.two_level->effect_label(mask),
                            table.two_level->alias_chain_label(chain), table.two_level->effect_label(chain.words[0].mask)));
    }
  }
  refuse(e, fmt::format("{}: the design does not estimate it", effect));
}

// A significance test the design has numbers for.
void require_test(const PlanExpectation& e, const Plan& plan, const DesignTable& table) {
  if (e.test != SignificanceTest::kAnova) {
    require_estimable(e, plan, table, e.effect);
    return;
  }
  const bool multi_level = !table.two_level && !table.screening;
  if (plan.design.type != DesignType::kFull || (!multi_level && plan.design.replicates < 2)) {
    refuse(e, "significant = \"anova\": only a complete factorial that is mixed-level or replicated has an ANOVA here; "
              "use \"lenth_me\" or \"lenth_sme\"");
  }
  if (doe::effect_order(effect_mask(plan, e.effect)) > 2) {
    refuse(e, fmt::format("{}: the ANOVA's terms are the main effects and two-factor interactions", e.effect));
  }
}

bool at_levels(const Plan& plan, const PlanRun& run, const RunLevels& levels);

std::string levels_label(const RunLevels& levels) {
  std::vector<std::string> out;
  for (const auto& [factor, level] : levels) out.push_back(factor + " = " + level);
  return fmt::format("{{{}}}", fmt::join(out, ", "));
}

void validate_best_runs(const PlanExpectation& e, const Plan& plan, const std::vector<PlanRun>& runs) {
  if (e.at.empty()) refuse(e, "at: give at least one run");
  for (const RunLevels& run : e.at) {
    for (const auto& [factor, level] : run) factor_index(plan, factor);
  }
  for (const auto& [factor, level] : e.among) factor_index(plan, factor);
  for (const RunLevels& levels : e.at) {
    const bool found = std::any_of(runs.begin(), runs.end(), [&](const PlanRun& r) {
      return at_levels(plan, r, levels) && at_levels(plan, r, e.among);
    });
    if (!found) refuse(e, fmt::format("at: no run of the design is at {}{}", levels_label(levels),
                                      e.among.empty() ? "" : " among " + levels_label(e.among)));
  }
}

// What a file's reader checks, for expectations built in C++ too.
void validate_values(const PlanExpectation& e) {
  if (!(e.tolerance >= 0.0) || !std::isfinite(e.tolerance)) refuse(e, fmt::format("tolerance = {} must be finite and >= 0", e.tolerance));
  const bool bounded = e.kind == ExpectationKind::kEffectBounds || e.kind == ExpectationKind::kResponseBounds ||
                       e.kind == ExpectationKind::kSobolBounds;
  if (bounded && !e.min && !e.max) refuse(e, "give min, max or both");
  if (e.min && e.max && *e.min > *e.max) refuse(e, fmt::format("max = {} is below min = {}", *e.max, *e.min));
  if (e.kind == ExpectationKind::kEffectSign && e.sign != -1 && e.sign != 1) refuse(e, "sign must be - or +");
  if (e.kind == ExpectationKind::kSignificance && !(e.alpha > 0.0 && e.alpha < 1.0)) refuse(e, fmt::format("alpha = {} must be in (0, 1)", e.alpha));
  if (e.kind == ExpectationKind::kOptimum && e.optimum_at.empty()) refuse(e, "optimum_at: give at least one factor's range");
}

// `design`: the plan's runs and table (none for a sampling design).
void validate_one(const PlanExpectation& e, const Plan& plan, const PlanResult* design) {
  const DesignTable* table = design ? &*design->design : nullptr;
  validate_values(e);
  value_index(e, plan.value_names());
  const std::vector<std::string> effects = named_effects(e);
  if (!effects.empty() && !table) refuse(e, fmt::format("a {} design has no effects", to_string(plan.design.type)));
  for (const std::string& effect : effects) {
    if (e.kind == ExpectationKind::kSignificance) require_test(e, plan, *table);
    else require_estimable(e, plan, *table, effect);
  }
  if (e.kind == ExpectationKind::kSobolBounds) {
    if (plan.design.type != DesignType::kSobol) refuse(e, "sobol: Sobol' indices need design.type = \"sobol\"");
    factor_index(plan, e.factor);
  }
  if (e.kind == ExpectationKind::kBestRuns) {
    if (!design) refuse(e, fmt::format("best_runs: a {} design has no designed runs", to_string(plan.design.type)));
    validate_best_runs(e, plan, design->runs);
  }
  if (e.kind == ExpectationKind::kOptimum) {
    if (!plan.design.surface()) refuse(e, "optimum_at: a fitted optimum needs a response-surface design (ccd, box_behnken, three_level, grid)");
    for (const auto& [factor, range] : e.optimum_at) factor_index(plan, factor);
  }
}

}  // namespace

namespace {

std::string number(double v) { return fmt::format("{:.6g}", v); }

ExpectationOutcome outcome(const PlanExpectation& e, std::string check, bool holds, double value, std::string detail) {
  return {std::move(check), holds, value, e.tolerance, std::move(detail), e.where};
}

// The effect `label` (canonical) of an analysis, NaN when the design has none of that name.
double effect_value(const ValueAnalysis& a, const std::string& label) {
  for (const doe::EffectEstimate& estimate : a.effects->effects) {
    if (estimate.label == label) return estimate.value;
  }
  return kNaN;
}

ExpectationOutcome check_sign(const PlanExpectation& e, const std::string& of, const ValueAnalysis& a, const std::string& x) {
  const double v = effect_value(a, x);
  const bool holds = e.sign < 0 ? v < -e.tolerance : v > e.tolerance;
  const std::string bound = e.sign < 0 ? "< " + number(-e.tolerance) : "> " + number(e.tolerance);
  return outcome(e, fmt::format("effect {} of {} is {}", x, of, e.sign < 0 ? "negative" : "positive"), holds, v,
                 fmt::format("{} = {}; must be {} (tolerance {})", x, number(v), bound, number(e.tolerance)));
}

ExpectationOutcome check_largest(const PlanExpectation& e, const std::string& of, const ValueAnalysis& a, const std::string& x) {
  const double v = std::abs(effect_value(a, x));
  std::string next = "none";
  double w = 0.0;
  for (const doe::EffectEstimate& other : a.effects->effects) {
    if (other.label != x && std::abs(other.value) >= w) w = std::abs(other.value), next = other.label;
  }
  return outcome(e, fmt::format("|{}| is the largest effect of {}", x, of), v - w > e.tolerance, v,
                 fmt::format("|{}| = {}; the next largest, |{}| = {}; must exceed it by {}", x, number(v), next, number(w),
                             number(e.tolerance)));
}

ExpectationOutcome check_order(const PlanExpectation& e, const std::string& of, const ValueAnalysis& a,
                               const std::vector<std::string>& labels) {
  bool holds = true;
  double margin = std::numeric_limits<double>::infinity();
  std::vector<std::string> shown;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const double v = std::abs(effect_value(a, labels[i]));
    shown.push_back(fmt::format("|{}| = {}", labels[i], number(v)));
    if (i == 0) continue;
    const double gap = std::abs(effect_value(a, labels[i - 1])) - v;
    margin = std::isnan(gap) ? gap : std::min(margin, gap);
    holds = holds && gap > e.tolerance;
  }
  return outcome(e, fmt::format("effects of {} in the order {}", of, fmt::join(labels, " > ")), holds, margin,
                 fmt::format("{}; each must exceed the next by {}", fmt::join(shown, ", "), number(e.tolerance)));
}

bool within(const PlanExpectation& e, double x) {
  return (!e.min || x >= *e.min - e.tolerance) && (!e.max || x <= *e.max + e.tolerance);
}

std::string bounds_text(const PlanExpectation& e) {
  return fmt::format("[{}, {}] (tolerance {})", e.min ? number(*e.min) : "-inf", e.max ? number(*e.max) : "inf",
                     number(e.tolerance));
}

ExpectationOutcome check_bounds(const PlanExpectation& e, const std::string& of, const ValueAnalysis& a, const std::string& x,
                                const std::string& ratio_to) {
  const double v = effect_value(a, x);
  const double shown = ratio_to.empty() ? v : std::abs(v) / std::abs(effect_value(a, ratio_to));
  const std::string what = ratio_to.empty() ? x : fmt::format("|{}| / |{}|", x, ratio_to);
  return outcome(e, fmt::format("{} of {} within bounds", what, of), std::isfinite(shown) && within(e, shown), shown,
                 fmt::format("{} = {}; must be within {}", what, number(shown), bounds_text(e)));
}

ExpectationOutcome check_significance(const PlanExpectation& e, const std::string& of, const ValueAnalysis& a,
                                      const std::string& x) {
  if (e.test == SignificanceTest::kAnova) {
    double p = kNaN;
    for (const doe::AnovaRow& row : a.anova->terms) {
      if (row.source == x) p = row.p_value;
    }
    return outcome(e, fmt::format("{} of {} is significant (ANOVA)", x, of), p < e.alpha - e.tolerance, p,
                   fmt::format("p = {}; must be below alpha = {} less {}", number(p), number(e.alpha), number(e.tolerance)));
  }
  const bool simultaneous = e.test == SignificanceTest::kLenthSme;
  const double margin = simultaneous ? a.lenth->sme : a.lenth->me;
  const double v = std::abs(effect_value(a, x));
  return outcome(e, fmt::format("{} of {} is beyond Lenth's {}", x, of, simultaneous ? "SME" : "ME"), v > margin + e.tolerance,
                 v, fmt::format("|{}| = {}; must exceed {} = {} by {}", x, number(v), simultaneous ? "SME" : "ME",
                                number(margin), number(e.tolerance)));
}

// The responses of every run (replicates and centre points included), in standard order.
std::vector<double> run_values(const PlanResult& r, std::size_t value) {
  std::vector<double> out;
  for (const PlanRun& run : r.runs) out.push_back(run.values[value]);
  return out;
}

ExpectationOutcome check_response(const PlanExpectation& e, const std::string& of, const std::vector<double>& y) {
  const auto missing = std::find_if(y.begin(), y.end(), [](double v) { return !std::isfinite(v); });
  const std::string what = fmt::format("{} of {}", to_string(e.statistic), of);
  if (missing != y.end()) {
    return outcome(e, what + " within bounds", false, kNaN,
                   fmt::format("run {} (standard order) has no value", missing - y.begin() + 1));
  }
  if (e.statistic == RunStatistic::kEach) {
    const auto outside = std::find_if(y.begin(), y.end(), [&](double v) { return !within(e, v); });
    const auto [low, high] = std::minmax_element(y.begin(), y.end());
    const std::size_t count = static_cast<std::size_t>(std::count_if(y.begin(), y.end(), [&](double v) { return !within(e, v); }));
    return outcome(e, what + " within bounds", outside == y.end(), outside == y.end() ? *high : *outside,
                   fmt::format("runs from {} to {}, {} of {} outside {}", number(*low), number(*high), count, y.size(),
                               bounds_text(e)));
  }
  double v = 0.0;
  if (e.statistic == RunStatistic::kMean) {
    for (const double x : y) v += x / static_cast<double>(y.size());
  } else {
    v = e.statistic == RunStatistic::kMin ? *std::min_element(y.begin(), y.end()) : *std::max_element(y.begin(), y.end());
  }
  return outcome(e, what + " within bounds", within(e, v), v, fmt::format("{} = {}; must be within {}", what, number(v),
                                                                          bounds_text(e)));
}

ExpectationOutcome check_sobol(const PlanExpectation& e, const std::string& of, const ValueAnalysis& a, std::size_t factor,
                               const std::string& name) {
  const sensitivity::SobolIndex& index = a.sobol->indices[factor];
  const double v = e.total ? index.ST : index.S, low = e.total ? index.ST_low : index.S_low;
  const double high = e.total ? index.ST_high : index.S_high;
  const std::string what = fmt::format("{}({}) of {}", e.total ? "S_T" : "S", name, of);
  const bool holds = e.interval ? within(e, low) && within(e, high) : within(e, v);
  return outcome(e, what + (e.interval ? " and its interval within bounds" : " within bounds"), holds, v,
                 fmt::format("{} = {} [{}, {}]; must be within {}", what, number(v), number(low), number(high), bounds_text(e)));
}

bool at_levels(const Plan& plan, const PlanRun& run, const RunLevels& levels) {
  for (const auto& [factor, level] : levels) {
    if (!same_level(run.levels[factor_index(plan, factor)], level, 1e-12)) return false;
  }
  return true;
}

std::string levels_text(const PlanRun& run, const Plan& plan) {
  std::vector<std::string> out;
  for (std::size_t f = 0; f < plan.factors.size(); ++f) out.push_back(plan.factors[f].name + " = " + run.levels[f]);
  return fmt::format("{}", fmt::join(out, ", "));
}

// Each distinct factorial run among `among` with its mean over the replicates, best first.
std::vector<std::pair<double, const PlanRun*>> ranked_runs(const PlanResult& r, const PlanExpectation& e, std::size_t value) {
  std::map<std::size_t, std::pair<double, int>> sums;
  std::map<std::size_t, const PlanRun*> first;
  for (const PlanRun& run : r.runs) {
    if ((run.centre && !r.design->surface) || !at_levels(r.plan, run, e.among)) continue;
    sums[run.row].first += run.values[value];
    ++sums[run.row].second;
    first.emplace(run.row, &run);
  }
  std::vector<std::pair<double, const PlanRun*>> out;
  for (const auto& [row, sum] : sums) out.emplace_back(sum.first / sum.second, first.at(row));
  std::stable_sort(out.begin(), out.end(), [&](const auto& a, const auto& b) {  // NaN last: a strict weak order
    if (std::isnan(a.first) || std::isnan(b.first)) return !std::isnan(a.first) && std::isnan(b.first);
    return e.lowest ? a.first < b.first : a.first > b.first;
  });
  return out;
}

ExpectationOutcome check_best_runs(const PlanExpectation& e, const std::string& of, const PlanResult& r, std::size_t value) {
  const auto ranked = ranked_runs(r, e, value);
  const std::size_t k = e.at.size();
  std::vector<std::string> among;
  for (const auto& [factor, level] : e.among) among.push_back(factor + " = " + level);
  const std::string what =
      fmt::format("the {} {} of {}{}", e.lowest ? "lowest" : "highest", k == 1 ? "run" : std::to_string(k) + " runs", of,
                  among.empty() ? "" : fmt::format(" among the runs at {}", fmt::join(among, ", ")));
  for (const auto& [mean, run] : ranked) {
    if (!std::isfinite(mean)) {
      return outcome(e, what, false, kNaN, fmt::format("run {} (standard order) has no value", run->standard_order + 1));
    }
  }
  if (ranked.size() < k) return outcome(e, what, false, kNaN, fmt::format("{} runs compete for {} places", ranked.size(), k));
  std::vector<std::string> best;
  std::vector<std::size_t> order(k);  // which `at` entry each best run stands for: one each
  for (std::size_t i = 0; i < k; ++i) {
    best.push_back(fmt::format("({}: {})", levels_text(*ranked[i].second, r.plan), number(ranked[i].first)));
    order[i] = i;
  }
  bool holds = false;
  do {
    bool all = true;
    for (std::size_t i = 0; i < k && all; ++i) all = at_levels(r.plan, *ranked[i].second, e.at[order[i]]);
    holds = all;
  } while (!holds && std::next_permutation(order.begin(), order.end()));
  const double gap = ranked.size() > k ? std::abs(ranked[k].first - ranked[k - 1].first) : std::numeric_limits<double>::infinity();
  holds = holds && gap > e.tolerance;
  return outcome(e, what, holds, ranked.front().first,
                 fmt::format("best {}; the next by {} (tolerance {})", fmt::join(best, ", "), number(gap), number(e.tolerance)));
}

ExpectationOutcome check_optimum(const PlanExpectation& e, const std::string& of, const Plan& plan, const SurfaceAnalysis& s) {
  const Eigen::VectorXd x = natural_point(plan, s.optimum.x);
  bool holds = (!e.min && !e.max) || within(e, s.optimum.value);
  std::vector<std::string> at;
  for (const auto& [factor, range] : e.optimum_at) {
    const double v = x[static_cast<Eigen::Index>(factor_index(plan, factor))];
    holds = holds && v >= range.first && v <= range.second;
    at.push_back(fmt::format("{} = {} in [{}, {}]", factor, number(v), number(range.first), number(range.second)));
  }
  const std::string value = e.min || e.max ? fmt::format("; its value {} within {}", number(s.optimum.value), bounds_text(e)) : "";
  return outcome(e, fmt::format("the fitted {} of {} where expected", plan.design.maximise ? "maximum" : "minimum", of), holds,
                 s.optimum.value, fmt::format("{}{}", fmt::join(at, ", "), value));
}

ExpectationOutcome check_effects(const PlanExpectation& e, const std::string& of, const PlanResult& r, const ValueAnalysis& a) {
  const auto label = [&](const std::string& x) { return canonical_effect(r.plan, x); };
  switch (e.kind) {
    case ExpectationKind::kEffectSign: return check_sign(e, of, a, label(e.effect));
    case ExpectationKind::kLargestEffect: return check_largest(e, of, a, label(e.effect));
    case ExpectationKind::kEffectOrder: {
      std::vector<std::string> labels;
      for (const std::string& x : e.order) labels.push_back(label(x));
      return check_order(e, of, a, labels);
    }
    case ExpectationKind::kEffectBounds: return check_bounds(e, of, a, label(e.effect), e.ratio_to.empty() ? "" : label(e.ratio_to));
    case ExpectationKind::kSignificance: return check_significance(e, of, a, label(e.effect));
    case ExpectationKind::kResponseBounds:
    case ExpectationKind::kSobolBounds:
    case ExpectationKind::kBestRuns:
    case ExpectationKind::kOptimum: break;
  }
  throw std::logic_error("check_effects: not an effect expectation");
}

ExpectationOutcome check_one(const PlanExpectation& e, const PlanResult& r) {
  const std::size_t value = value_index(e, r.value_names);
  const std::string& of = r.value_names[value];
  const ValueAnalysis& a = r.analyses[value];
  switch (e.kind) {
    case ExpectationKind::kResponseBounds: return check_response(e, of, run_values(r, value));
    case ExpectationKind::kBestRuns: return check_best_runs(e, of, r, value);
    case ExpectationKind::kOptimum:
      if (!a.surface) break;
      return check_optimum(e, of, r.plan, *a.surface);
    case ExpectationKind::kSobolBounds:
      if (!a.sobol) break;
      return check_sobol(e, of, a, factor_index(r.plan, e.factor), e.factor);
    case ExpectationKind::kEffectSign:
    case ExpectationKind::kLargestEffect:
    case ExpectationKind::kEffectOrder:
    case ExpectationKind::kEffectBounds:
    case ExpectationKind::kSignificance:
      if (e.kind == ExpectationKind::kSignificance ? (e.test == SignificanceTest::kAnova ? !a.anova : !a.lenth || !a.effects)
                                                   : !a.effects) {
        break;
      }
      return check_effects(e, of, r, a);
  }
  return outcome(e, fmt::format("{} of {}", to_string(e.kind), of), false, kNaN,
                 a.not_analysed.empty() ? "not analysed" : "not analysed: " + a.not_analysed);
}

}  // namespace

std::string canonical_effect(const Plan& plan, const std::string& effect) {
  const doe::EffectMask mask = effect_mask(plan, effect);
  std::string out;
  for (std::size_t f = 0; f < plan.factors.size(); ++f) {
    if (mask & (doe::EffectMask{1} << f)) out += (out.empty() ? "" : ":") + plan.factors[f].name;
  }
  return out;
}

void validate_expectations(const Plan& plan) {
  if (plan.expectations.empty()) return;
  std::optional<PlanResult> design;  // once for every expectation
  if (!plan.design.sampling()) design = plan_runs(plan);
  for (const PlanExpectation& e : plan.expectations) {
    try {
      validate_one(e, plan, design ? &*design : nullptr);
    } catch (const std::invalid_argument& error) {
      const std::string what = error.what();
      if (what.find(": expect: ") != std::string::npos) throw;
      refuse(e, what);
    }
  }
}

std::vector<ExpectationOutcome> check_expectations(const PlanResult& result) {
  std::vector<ExpectationOutcome> out;
  for (const PlanExpectation& e : result.plan.expectations) out.push_back(check_one(e, result));
  return out;
}

bool all_hold(const std::vector<ExpectationOutcome>& outcomes) {
  return std::all_of(outcomes.begin(), outcomes.end(), [](const ExpectationOutcome& o) { return o.holds; });
}

}  // namespace cdpr::studies
