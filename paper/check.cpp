#include "paper/check.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "paper/claims.hpp"
#include "paper/paper_plan.hpp"
#include "paper/paper_study.hpp"

namespace cdpr::paper {

namespace {

OptimumSettings check_optimum_settings(const CheckSettings& settings) {
  OptimumSettings optimum = optimum_settings({settings.index, settings.rw_max}, settings.locus);
  optimum.n_rp = optimum.n_h = settings.n_map;
  return optimum;
}

// The pulleys of the E sweep: Table 3's before the optimum is known (for validation), then
// the optima found.
struct Table3Pulleys {};

YoungSettings check_young_settings(const CheckSettings& settings, Table3Pulleys) {
  YoungSettings young;
  young.index = settings.index;
  young.rw_max = settings.rw_max;
  young.n_e = settings.n_e;
  return young;
}

YoungSettings check_young_settings(const CheckSettings& settings, const OptimumResult& optimum) {
  YoungSettings young = young_settings({settings.index, settings.rw_max}, optimum);
  young.n_e = settings.n_e;
  return young;
}

void print_claims(std::ostream& out, const std::vector<TestedClaim>& claims, std::size_t* passed, std::size_t* failed) {
  for (const TestedClaim& c : claims) {
    if (!c.asserted()) continue;
    fmt::print(out, "  [{}] {}: {}\n", c.outcome.holds ? "pass" : "FAIL", c.outcome.name, c.outcome.detail);
    ++(c.outcome.holds ? *passed : *failed);
  }
}

void print_not_asserted(std::ostream& out, const std::vector<TestedClaim>& claims) {
  bool first = true;
  for (const TestedClaim& c : claims) {
    if (c.asserted()) continue;
    if (first) fmt::print(out, "Not asserted (our reproduction differs; see docs/studies.md):\n");
    first = false;
    fmt::print(out, "  [{}] {}: {} ({})\n", c.outcome.holds ? "holds" : "differs", c.outcome.name, c.outcome.detail,
               c.claim->differs);
  }
}

}  // namespace

void validate(const studies::StudyContext& ctx, const CheckSettings& settings) {
  const std::vector<std::string> labels = plan_effect_labels();
  if (!settings.flip_effect.empty() && std::find(labels.begin(), labels.end(), settings.flip_effect) == labels.end()) {
    throw std::invalid_argument(fmt::format("--flip-effect \"{}\" is not an effect of the plan (one of {})",
                                            settings.flip_effect, fmt::join(labels, ", ")));
  }
  validate(ctx, check_optimum_settings(settings));
  validate(ctx, check_young_settings(settings, Table3Pulleys{}));
}

bool run_check(const studies::StudyContext& ctx, const CheckSettings& settings, std::ostream& out) {
  validate(ctx, settings);
  DoeResult doe = run_and_write_doe(ctx.in(ctx.out_dir + "/doe"), {settings.index, settings.rw_max});
  const OptimumResult optimum = run_and_write_optimum(ctx.in(ctx.out_dir + "/optimum"), check_optimum_settings(settings));
  const YoungResult young = run_and_write_young(ctx.in(ctx.out_dir + "/young"), check_young_settings(settings, optimum));
  if (!settings.flip_effect.empty()) flip_effect(settings.flip_effect, &doe);

  const PaperResults results{nullptr, &doe, &optimum, &young};
  const std::vector<TestedClaim> claims = test_all_claims(results);  // without §3: cdpr check does not run it
  fmt::print(out, "\nThe paper's claims at reduced resolution (index: {}; RW spacing {:g} m){}:\n",
             studies::describe(settings.index),
             settings.rw_max.spacing,
             settings.flip_effect.empty() ? "" : fmt::format(", effect {} flipped on purpose", settings.flip_effect));
  std::size_t passed = 0, failed = 0;
  print_claims(out, claims, &passed, &failed);
  print_not_asserted(out, claims);
  fmt::print(out, "{} passed, {} failed\n", passed, failed);
  return failed == 0;
}

}  // namespace cdpr::paper
