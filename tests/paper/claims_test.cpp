// The one list of the paper's claims: well formed, evaluated on synthetic results whose
// outcome is known, and silent when their study did not run.
#include <catch2/catch.hpp>

#include <set>

#include "paper/claims.hpp"
#include "paper/paper_values.hpp"

using namespace cdpr;

namespace {

paper::OptimumResult optimum_with(double sr_slope, double dr_slope, double sr_index, double dr_index) {
  paper::OptimumResult o;
  for (auto [joint, slope, index] : {std::tuple{core::Joint::kSR, sr_slope, sr_index},
                                     std::tuple{core::Joint::kDR, dr_slope, dr_index}}) {
    paper::JointOptimum j;
    j.joint = joint;
    j.line = sensitivity::OriginLineFit{slope, 0.0, 0.0};
    j.per_r_p.line = j.line;
    j.per_h.line = sensitivity::OriginLineFit{slope * 1.3, 0.0, 0.0};
    j.best = {"grid", 0.05, 0.1, index, std::nullopt};
    o.joints.push_back(j);
  }
  return o;
}

paper::YoungResult young_with(double sr_width, double dr_width, double crossing) {
  paper::YoungResult y;
  for (auto [joint, width] : {std::pair{core::Joint::kSR, sr_width}, std::pair{core::Joint::kDR, dr_width}}) {
    paper::PulleyYoung p;
    p.pulley.joint = joint;
    p.band.relative_width = width;
    p.band.min = joint == core::Joint::kSR ? 0.050 : 0.020;
    p.band.max = joint == core::Joint::kSR ? 0.055 : 0.027;
    p.crossings.points.push_back({crossing, 0.0, 0, false});
    y.pulleys.push_back(p);
  }
  return y;
}

std::map<std::string, bool> outcomes(const paper::PaperResults& r, paper::ClaimScope scope) {
  std::map<std::string, bool> out;
  for (const paper::TestedClaim& c : paper::test_claims(r, scope)) out[c.outcome.name] = c.outcome.holds;
  return out;
}

}  // namespace

TEST_CASE("Claims: every claim names its source, the ones we do not reproduce say why", "[paper][claims]") {
  std::set<paper::ClaimScope> scopes;
  for (const paper::Claim& c : paper::claims()) {
    CHECK_FALSE(c.source.empty());
    CHECK(static_cast<bool>(c.evaluate));
    scopes.insert(c.scope);
  }
  CHECK(scopes.size() == 4);
  // No results, no outcomes.
  for (auto scope : {paper::ClaimScope::kSection3, paper::ClaimScope::kDoe, paper::ClaimScope::kOptimum, paper::ClaimScope::kYoung}) {
    CHECK(paper::test_claims({}, scope).empty());
  }
  CHECK(paper::test_all_claims({}).empty());
}

TEST_CASE("Claims: all of them in report order, and those of one scope", "[paper][claims]") {
  const paper::OptimumResult optimum = optimum_with(3.0, 1.2, 0.05, 0.02);
  const paper::YoungResult young = young_with(0.04, 0.17, 1.6);
  paper::PaperResults r;
  r.optimum = &optimum;
  r.young = &young;
  const std::vector<paper::TestedClaim> all = paper::test_all_claims(r);
  const std::vector<paper::TestedClaim> of_optimum = paper::test_claims(r, paper::ClaimScope::kOptimum);
  const std::vector<paper::TestedClaim> of_young = paper::test_claims(r, paper::ClaimScope::kYoung);
  REQUIRE(all.size() == of_optimum.size() + of_young.size());
  const std::vector<paper::TestedClaim> only_young = paper::of_scope(all, paper::ClaimScope::kYoung);
  REQUIRE(only_young.size() == of_young.size());
  for (std::size_t i = 0; i < of_young.size(); ++i) {
    CHECK(all[of_optimum.size() + i].claim == of_young[i].claim);
    CHECK(only_young[i].outcome.name == of_young[i].outcome.name);
  }
  CHECK(paper::of_scope(all, paper::ClaimScope::kDoe).empty());
}

TEST_CASE("Claims of §4.3: the slopes against the paper's with their tolerance", "[paper][claims]") {
  const double sr = paper::table().optimum(core::Joint::kSR)->slope, dr = paper::table().optimum(core::Joint::kDR)->slope;
  const paper::OptimumResult near = optimum_with(sr * 1.05, dr * 0.95, 0.05, 0.02);
  paper::PaperResults r;
  r.optimum = &near;
  auto o = outcomes(r, paper::ClaimScope::kOptimum);
  CHECK(o.at("slope of D_SR (best h for each r_p) within 10 % of the paper's"));
  CHECK(o.at("slope of D_DR (best h for each r_p) within 10 % of the paper's"));
  CHECK_FALSE(o.at("slope of D_SR (best r_p for each h) within 10 % of the paper's"));
  CHECK(o.at("D_DR is flatter than D_SR"));
  CHECK(o.at("DR* has the smaller optimal index"));
  CHECK(o.count("SR* is at least as good as every SR test of the plan") == 0);  // needs the plan's results

  const paper::OptimumResult far = optimum_with(sr * 0.7, sr * 0.8, 0.02, 0.05);
  r.optimum = &far;
  o = outcomes(r, paper::ClaimScope::kOptimum);
  CHECK_FALSE(o.at("slope of D_SR (best h for each r_p) within 10 % of the paper's"));
  CHECK_FALSE(o.at("slope of D_DR (best h for each r_p) within 10 % of the paper's"));
  CHECK_FALSE(o.at("D_DR is flatter than D_SR"));
  CHECK_FALSE(o.at("DR* has the smaller optimal index"));
}

TEST_CASE("Claims of §5: widths, bands and crossings", "[paper][claims]") {
  const paper::YoungResult as_paper = young_with(0.033, 0.22, 1.4);
  paper::PaperResults r;
  r.young = &as_paper;
  auto o = outcomes(r, paper::ClaimScope::kYoung);
  CHECK(o.at("SR* is less sensitive to E than DR*"));
  CHECK(o.at("DR* stays below SR* for every E"));
  CHECK(o.at("SR*: E_min and E_max cross near the paper's 1.55 m"));
  CHECK(o.at("DR*: E_min and E_max cross near the paper's 1.23 m"));

  const paper::YoungResult reversed = young_with(0.22, 0.033, 2.5);
  r.young = &reversed;
  o = outcomes(r, paper::ClaimScope::kYoung);
  CHECK_FALSE(o.at("SR* is less sensitive to E than DR*"));
  CHECK_FALSE(o.at("SR*: E_min and E_max cross near the paper's 1.55 m"));
}
