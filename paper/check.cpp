#include "paper/check.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "paper/claims.hpp"
#include "paper/paper_study.hpp"

namespace cdpr::paper {

namespace {

const std::vector<std::string> kEffectLabels = {"J", "h", "r_p", "J:h", "J:r_p", "h:r_p", "J:h:r_p"};

OptimumSettings check_optimum_settings(const CheckSettings& settings) {
  OptimumSettings optimum = optimum_settings({settings.points, settings.rw_spacing});
  optimum.n_rp = optimum.n_h = settings.n_map;
  return optimum;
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
    if (first) fmt::print(out, "Not asserted (our reproduction differs; see README):\n");
    first = false;
    fmt::print(out, "  [{}] {}: {} ({})\n", c.outcome.holds ? "holds" : "differs", c.outcome.name, c.outcome.detail,
               c.claim->differs);
  }
}

}  // namespace

void validate(const studies::StudyContext& ctx, const CheckSettings& settings) {
  if (!settings.flip_effect.empty() &&
      std::find(kEffectLabels.begin(), kEffectLabels.end(), settings.flip_effect) == kEffectLabels.end()) {
    throw std::invalid_argument(fmt::format("--flip-effect \"{}\" is not an effect of the plan (one of {})",
                                            settings.flip_effect, fmt::join(kEffectLabels, ", ")));
  }
  validate(ctx, check_optimum_settings(settings));
  YoungSettings young;
  young.n_e = settings.n_e;
  validate(ctx, young);
}

bool run_check(const studies::StudyContext& ctx, const CheckSettings& settings, std::ostream& out) {
  validate(ctx, settings);
  DoeResult doe = run_and_write_doe(ctx.in(ctx.out_dir + "/doe"), {settings.points, settings.rw_spacing});
  const OptimumResult optimum = run_and_write_optimum(ctx.in(ctx.out_dir + "/optimum"), check_optimum_settings(settings));
  YoungSettings young_at = young_settings({settings.points, settings.rw_spacing}, optimum);
  young_at.n_e = settings.n_e;
  const YoungResult young = run_and_write_young(ctx.in(ctx.out_dir + "/young"), young_at);
  if (!settings.flip_effect.empty()) flip_effect(settings.flip_effect, &doe);

  const PaperResults results{nullptr, &doe, &optimum, &young};
  std::vector<TestedClaim> claims;
  for (ClaimScope scope : {ClaimScope::kDoe, ClaimScope::kOptimum, ClaimScope::kYoung}) {
    const std::vector<TestedClaim> part = test_claims(results, scope);
    claims.insert(claims.end(), part.begin(), part.end());
  }
  fmt::print(out, "\nThe paper's claims at reduced resolution (N = {}, RW spacing {:g} m){}:\n", settings.points,
             settings.rw_spacing,
             settings.flip_effect.empty() ? "" : fmt::format(", effect {} flipped on purpose", settings.flip_effect));
  std::size_t passed = 0, failed = 0;
  print_claims(out, claims, &passed, &failed);
  print_not_asserted(out, claims);
  fmt::print(out, "{} passed, {} failed\n", passed, failed);
  return failed == 0;
}

}  // namespace cdpr::paper
