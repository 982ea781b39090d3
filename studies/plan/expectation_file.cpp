#include "studies/plan/expectation_file.hpp"

#include <fmt/format.h>

#include <array>

namespace cdpr::studies {

namespace {

// The keys that say which kind an expectation is, one per table.
constexpr std::array<std::pair<const char*, ExpectationKind>, 8> kKindKeys{{
    {"sign", ExpectationKind::kEffectSign},
    {"largest", ExpectationKind::kLargestEffect},
    {"order", ExpectationKind::kEffectOrder},
    {"significant", ExpectationKind::kSignificance},
    {"statistic", ExpectationKind::kResponseBounds},
    {"sobol", ExpectationKind::kSobolBounds},
    {"best_runs", ExpectationKind::kBestRuns},
    {"optimum_at", ExpectationKind::kOptimum},
}};

ExpectationKind kind_of(const Section& s) {
  std::vector<std::string> given;
  ExpectationKind kind = ExpectationKind::kEffectBounds;
  for (const auto& [key, k] : kKindKeys) {
    if (s.find(key)) given.push_back(key), kind = k;
  }
  if (given.size() > 1) {
    fail(s.source(), s.table(), s.name(), fmt::format("one check per [[expect]]: {} given together", fmt::join(given, ", ")));
  }
  if (given.empty() && !s.find("effect")) {
    fail(s.source(), s.table(), s.name(),
         "say what to check: sign, largest, order, significant, statistic, sobol, best_runs or optimum_at (or effect with "
         "min/max)");
  }
  return kind;
}

std::vector<std::string> allowed_keys(ExpectationKind kind) {
  std::vector<std::string> keys{"response", "tolerance"};
  const auto add = [&](std::initializer_list<const char*> more) { keys.insert(keys.end(), more.begin(), more.end()); };
  switch (kind) {
    case ExpectationKind::kEffectSign: add({"effect", "sign"}); break;
    case ExpectationKind::kLargestEffect: add({"largest"}); break;
    case ExpectationKind::kEffectOrder: add({"order"}); break;
    case ExpectationKind::kEffectBounds: add({"effect", "ratio_to", "min", "max"}); break;
    case ExpectationKind::kSignificance: add({"effect", "significant", "alpha"}); break;
    case ExpectationKind::kResponseBounds: add({"statistic", "min", "max"}); break;
    case ExpectationKind::kSobolBounds: add({"sobol", "index", "interval", "min", "max"}); break;
    case ExpectationKind::kBestRuns: add({"best_runs", "at", "among"}); break;
    case ExpectationKind::kOptimum: add({"optimum_at", "min", "max"}); break;
  }
  return keys;
}

template <typename Names>
auto named(const Section& s, const std::string& key, const Names& names, const std::string& what) {
  const toml::node& n = s.require(key);
  const std::string text = s.text(key);
  for (const auto value : names.values()) {
    if (names.name(value) == text) return value;
  }
  fail(s.source(), n, s.key(key), fmt::format("\"{}\" is not one of {}", text, what));
}

// A table of factor = level (a label or a number), as written.
RunLevels run_levels(const Section& s, const toml::node& n, const std::string& key) {
  const toml::table* t = n.as_table();
  if (!t || t->empty()) fail(s.source(), n, key, "must be a table of factor = level, e.g. { J = \"dr\", h = 0.1 }");
  RunLevels out;
  for (const auto& [factor, level] : *t) {
    if (level.is_string()) out.emplace_back(std::string(factor.str()), std::string(*level.value<std::string>()));
    else out.emplace_back(std::string(factor.str()), fmt::format("{}", s.as_number(level, key + "." + std::string(factor.str()))));
  }
  return out;
}

void read_bounds(const Section& s, PlanExpectation* e) {
  if (s.find("min")) e->min = s.number("min");
  if (s.find("max")) e->max = s.number("max");
  if (!e->min && !e->max) fail(s.source(), s.table(), s.key("min"), "give min, max or both");
  if (e->min && e->max && *e->min > *e->max) {
    fail(s.source(), s.require("max"), s.key("max"), fmt::format("max = {} is below min = {}", *e->max, *e->min));
  }
}

void read_best_runs(const Section& s, PlanExpectation* e) {
  const std::string best = s.text("best_runs");
  if (best != "lowest" && best != "highest") {
    fail(s.source(), s.require("best_runs"), s.key("best_runs"), fmt::format("\"{}\" is not lowest or highest", best));
  }
  e->lowest = best == "lowest";
  const toml::node& at = s.require("at");
  if (const toml::array* runs = at.as_array()) {
    for (const toml::node& run : *runs) e->at.push_back(run_levels(s, run, s.key("at")));
  } else {
    e->at.push_back(run_levels(s, at, s.key("at")));
  }
  if (e->at.empty()) fail(s.source(), at, s.key("at"), "give at least one run");
  if (const toml::node* among = s.find("among")) e->among = run_levels(s, *among, s.key("among"));
}

void read_order(const Section& s, PlanExpectation* e) {
  const toml::node& n = s.require("order");
  const toml::array* a = n.as_array();
  if (!a || a->size() < 2) fail(s.source(), n, s.key("order"), "must be an array of at least 2 effects, largest first");
  for (const toml::node& x : *a) {
    if (!x.is_string()) fail(s.source(), x, s.key("order"), "must hold effect names such as \"J:r_p\"");
    e->order.emplace_back(*x.value<std::string>());
  }
}

void read_optimum(const Section& s, PlanExpectation* e) {
  const toml::node& n = s.require("optimum_at");
  const toml::table* t = n.as_table();
  const std::string key = s.key("optimum_at");
  if (!t || t->empty()) fail(s.source(), n, key, "must be a table of factor = [low, high], e.g. { r_p = [0.03, 0.04] }");
  for (const auto& [factor, range] : *t) {
    const toml::array* a = range.as_array();
    if (!a || a->size() != 2) fail(s.source(), range, key + "." + std::string(factor.str()), "must be [low, high]");
    const double low = s.as_number(*a->get(0), key), high = s.as_number(*a->get(1), key);
    if (low > high) fail(s.source(), range, key + "." + std::string(factor.str()), fmt::format("{} is above {}", low, high));
    e->optimum_at.emplace_back(std::string(factor.str()), std::make_pair(low, high));
  }
  if (s.find("min")) e->min = s.number("min");
  if (s.find("max")) e->max = s.number("max");
}

void read_kind(const Section& s, PlanExpectation* e) {
  switch (e->kind) {
    case ExpectationKind::kEffectSign: {
      e->effect = s.text("effect");
      const std::string sign = s.text("sign");
      if (sign != "-" && sign != "+") fail(s.source(), s.require("sign"), s.key("sign"), "must be \"-\" or \"+\"");
      e->sign = sign == "-" ? -1 : 1;
      break;
    }
    case ExpectationKind::kLargestEffect: e->effect = s.text("largest"); break;
    case ExpectationKind::kEffectOrder: read_order(s, e); break;
    case ExpectationKind::kEffectBounds:
      e->effect = s.text("effect");
      e->ratio_to = s.optional_text("ratio_to").value_or("");
      read_bounds(s, e);
      break;
    case ExpectationKind::kSignificance:
      e->effect = s.text("effect");
      e->test = named(s, "significant", kSignificanceTestNames, "lenth_me, lenth_sme, anova");
      e->alpha = s.number_or("alpha", 0.05);
      if (!(e->alpha > 0.0 && e->alpha < 1.0)) fail(s.source(), s.require("alpha"), s.key("alpha"), "must be in (0, 1)");
      break;
    case ExpectationKind::kResponseBounds:
      e->statistic = named(s, "statistic", kRunStatisticNames, "each, mean, min, max");
      read_bounds(s, e);
      break;
    case ExpectationKind::kSobolBounds: {
      e->factor = s.text("sobol");
      const std::string index = s.optional_text("index").value_or("S");
      if (index != "S" && index != "ST") fail(s.source(), s.require("index"), s.key("index"), "must be \"S\" or \"ST\"");
      e->total = index == "ST";
      e->interval = s.flag_or("interval", false);
      read_bounds(s, e);
      break;
    }
    case ExpectationKind::kBestRuns: read_best_runs(s, e); break;
    case ExpectationKind::kOptimum: read_optimum(s, e); break;
  }
}

}  // namespace

PlanExpectation parse_expectation(const Section& s) {
  PlanExpectation e;
  e.kind = kind_of(s);
  reject_unknown(s.source(), s.table(), s.name(), allowed_keys(e.kind));
  e.where = where(s.source(), s.table());
  e.response = s.optional_text("response").value_or("");
  const toml::node* tolerance = s.find("tolerance");
  if (!tolerance) {
    fail(s.source(), s.table(), s.key("tolerance"), "missing: every expectation states its tolerance (0 for none), in the "
                                                    "unit of what it checks");
  }
  e.tolerance = s.as_number(*tolerance, s.key("tolerance"));
  if (e.tolerance < 0.0) fail(s.source(), *tolerance, s.key("tolerance"), fmt::format("{} must be >= 0", e.tolerance));
  read_kind(s, &e);
  return e;
}

}  // namespace cdpr::studies
