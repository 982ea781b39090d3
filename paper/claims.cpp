#include "paper/claims.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>

#include "paper/paper_values.hpp"

namespace cdpr::paper {

namespace {

using Outcomes = std::vector<ClaimOutcome>;

// Fig. 12: where the plane's minimum and maximum lie. `centre_is_min`: SR (smallest error at
// the centre, largest towards the corners); otherwise CDPR4_DR (the reverse).
Outcomes plane_ordering(const PaperResults& r, const std::string& preset, core::Joint joint, bool centre_is_min) {
  const Section3Configuration* c = r.section3->find(preset, joint);
  if (!c || !c->plane.min_error) return {};
  const studies::PlaneSummary& p = c->plane;
  if (!p.corner_error || !p.centre_error) {
    return {{c->name + ": orderings of Fig. 12", false,
             fmt::format("not evaluated: no feasible node near the centre or within {:g} m of a corner",
                         studies::kCornerRadius)}};
  }
  const Eigen::Vector2d& at_centre = centre_is_min ? p.min_at : p.max_at;
  const Eigen::Vector2d& at_corner = centre_is_min ? p.max_at : p.min_at;
  const double to_centre = at_centre.norm(), corner_to_corner = studies::distance_to_nearest_pulley(c->robot, at_corner);
  const double centre = *p.centre_error, corner = *p.corner_error;
  const bool corners_right = centre_is_min ? corner > centre : corner < centre;
  const bool holds = to_centre < 1.0 && corner_to_corner < at_corner.norm() && corners_right;
  const double e_centre = centre_is_min ? *p.min_error : *p.max_error;
  const double e_corner = centre_is_min ? *p.max_error : *p.min_error;
  const char* lo = centre_is_min ? "min" : "max";
  const char* hi = centre_is_min ? "max" : "min";
  return {{c->name + (centre_is_min ? ": smallest error at the centre, largest towards the corners"
                                    : ": largest error at the centre, smallest towards the corners"),
           holds,
           fmt::format("{} {:.1f} mm at {:.2f} m from the centre; {} {:.1f} mm at {:.2f} m from a corner; "
                       "centre {:.1f} mm, corners {:.1f} mm",
                       lo, e_centre * 1e3, to_centre, hi, e_corner * 1e3, corner_to_corner, centre * 1e3, corner * 1e3)}};
}

const PlaneComparison* comparison(const PaperResults& r, const std::string& preset) {
  for (const PlaneComparison& c : r.section3->plane_comparisons) {
    if (c.preset == preset) return &c;
  }
  return nullptr;
}

Outcomes dr_max_below_sr_min(const PaperResults& r, const std::string& preset) {
  if (!comparison(r, preset)) return {};
  const double sr_min = *r.section3->find(preset, core::Joint::kSR)->plane.min_error;
  const double dr_max = *r.section3->find(preset, core::Joint::kDR)->plane.max_error;
  return {{preset + ": the largest DR error below the smallest SR error over the plane", dr_max < sr_min,
           fmt::format("DR max {:.1f} mm vs SR min {:.1f} mm", dr_max * 1e3, sr_min * 1e3)}};
}

Outcomes dr_below_sr_everywhere(const PaperResults& r, const std::string& preset) {
  const PlaneComparison* c = comparison(r, preset);
  if (!c) return {};
  return {{preset + ": DR error below SR error at every node of the plane", c->dr_above == 0,
           c->dr_above == 0 ? fmt::format("DR below SR on all {} nodes", c->both_feasible)
                            : fmt::format("DR above SR on {} of {} nodes, all within {:.2f} m of the centre",
                                          c->dr_above, c->both_feasible, c->farthest_dr_above)}};
}

Outcomes dr_volume_above_sr(const PaperResults& r, const std::string& preset) {
  if (!comparison(r, preset)) return {};
  const auto key = [](double limit) { return fmt::format("{:g}", limit); };
  std::map<std::string, double> sr, dr;  // by the limit's printed key, as the summaries list them
  for (const auto& v : r.section3->find(preset, core::Joint::kSR)->volume.limits) sr[key(v.limit)] = v.R_V;
  for (const auto& v : r.section3->find(preset, core::Joint::kDR)->volume.limits) dr[key(v.limit)] = v.R_V;
  Outcomes out;
  for (const auto& [limit, rv_sr] : sr) {
    if (!dr.count(limit)) continue;
    out.push_back({fmt::format("{}: R_V({}) of DR above SR", preset, limit), dr[limit] > rv_sr,
                   fmt::format("DR {:.3f} vs SR {:.3f}", dr[limit], rv_sr)});
  }
  return out;
}

double magnitude(const DoeResult& d, const char* label) { return std::abs(d.effects.at(label)); }

std::string largest_effect(const DoeResult& d) {
  std::string largest;
  for (const auto& [label, value] : d.effects) {
    if (largest.empty() || std::abs(value) > std::abs(d.effects.at(largest))) largest = label;
  }
  return largest;
}

std::vector<int> tests_by_index(const DoeResult& d) {
  std::vector<int> ranked;
  for (const PlanTest& t : d.tests) ranked.push_back(t.test);
  std::stable_sort(ranked.begin(), ranked.end(), [&](int a, int b) { return d.test(a).index < d.test(b).index; });
  return ranked;
}

std::vector<Claim> section3_claims() {
  const std::string cdpr4_dr_above =
      "with the winches at the floor (MODEL.md §1) CDPR4_DR is above CDPR4_SR near the centre of the plane; it holds "
      "with the winches at 2.5 m or higher (docs/conventions.md)";
  std::vector<Claim> out = {
      {ClaimScope::kSection3, "Fig. 12", "", [](const PaperResults& r) { return plane_ordering(r, "cdpr3", core::Joint::kSR, true); }},
      {ClaimScope::kSection3, "Fig. 12", "", [](const PaperResults& r) { return plane_ordering(r, "cdpr4", core::Joint::kSR, true); }},
      {ClaimScope::kSection3, "Fig. 12", "", [](const PaperResults& r) { return plane_ordering(r, "cdpr4", core::Joint::kDR, false); }}};
  for (const std::string preset : {"cdpr3", "cdpr4"}) {
    const std::string differs = preset == "cdpr4" ? cdpr4_dr_above : "";
    out.push_back({ClaimScope::kSection3, "§3.3.2", differs, [preset](const PaperResults& r) { return dr_max_below_sr_min(r, preset); }});
    out.push_back({ClaimScope::kSection3, "§3.3.2", differs, [preset](const PaperResults& r) { return dr_below_sr_everywhere(r, preset); }});
    out.push_back({ClaimScope::kSection3, "Fig. 13", "", [preset](const PaperResults& r) { return dr_volume_above_sr(r, preset); }});
  }
  return out;
}

Outcomes largest_is_j_rp(const DoeResult& d) {
  const std::string largest = largest_effect(d);
  return {{"|J:r_p| is the largest effect", largest == "J:r_p",
           fmt::format("largest |effect| {} = {:.1f} mm; tolerance: none (exact ordering)", largest,
                       std::abs(d.effects.at(largest)) * 1e3)}};
}

// DR gains from a large r_p where SR loses (test 6 is DR's best, test 2 SR's worst, §4.2.2):
// the J x r_p interaction is negative.
Outcomes j_rp_negative(const DoeResult& d) {
  const double v = d.effects.at("J:r_p"), largest = std::abs(d.effects.at(largest_effect(d)));
  return {{"effect J:r_p is negative", v < 0 && std::abs(v) > 0.1 * largest,
           fmt::format("J:r_p = {:+.1f} mm; must have sign - and exceed 10 % of the largest ({:.1f} mm)", v * 1e3,
                       0.1 * largest * 1e3)}};
}

Outcomes j_h_not_negligible(const DoeResult& d) {
  return {{"the h x joint interaction is not negligible", magnitude(d, "J:h") >= 0.1 * magnitude(d, "J:r_p"),
           fmt::format("|J:h| = {:.1f} mm; must be at least 10 % of |J:r_p| = {:.1f} mm", magnitude(d, "J:h") * 1e3,
                       0.1 * magnitude(d, "J:r_p") * 1e3)}};
}

Outcomes joint_alone_small(const DoeResult& d) {
  return {{"joint alone is small", magnitude(d, "J") < magnitude(d, "J:h") && magnitude(d, "J") < 0.25 * magnitude(d, "J:r_p"),
           fmt::format("|J| = {:.1f} mm; must be below |J:h| = {:.1f} mm and 25 % of |J:r_p| = {:.1f} mm",
                       magnitude(d, "J") * 1e3, magnitude(d, "J:h") * 1e3, 0.25 * magnitude(d, "J:r_p") * 1e3)}};
}

Outcomes third_order_weakest(const DoeResult& d) {
  const double weakest_second = std::min({magnitude(d, "J:h"), magnitude(d, "J:r_p"), magnitude(d, "h:r_p")});
  return {{"third order is the weakest interaction", magnitude(d, "J:h:r_p") < 0.5 * weakest_second,
           fmt::format("|J:h:r_p| = {:.1f} mm; must be below half the weakest second order ({:.1f} mm)",
                       magnitude(d, "J:h:r_p") * 1e3, 0.5 * weakest_second * 1e3)}};
}

Outcomes tests_1_6_lowest(const DoeResult& d) {
  const std::vector<int> ranked = tests_by_index(d);
  return {{"tests 1 and 6 are the lowest", std::min(ranked[0], ranked[1]) == 1 && std::max(ranked[0], ranked[1]) == 6,
           fmt::format("lowest tests {} ({:.1f} mm) and {} ({:.1f} mm)", ranked[0], d.test(ranked[0]).index * 1e3,
                       ranked[1], d.test(ranked[1]).index * 1e3)}};
}

Outcomes test_7_highest(const DoeResult& d) {
  const int highest = tests_by_index(d).back();
  return {{"test 7 is the highest", highest == 7,
           fmt::format("highest test {} ({:.1f} mm)", highest, d.test(highest).index * 1e3)}};
}

Outcomes test_2_worst_sr(const DoeResult& d) {
  const auto y = [&](int t) { return d.test(t).index; };
  return {{"test 2 is the worst SR", std::max({y(1), y(3), y(4)}) < y(2),
           fmt::format("SR tests 1-4: {:.1f}, {:.1f}, {:.1f}, {:.1f} mm", y(1) * 1e3, y(2) * 1e3, y(3) * 1e3, y(4) * 1e3)}};
}

Outcomes rw_c_is_test_6(const DoeResult& d) {
  const PlanTest& smallest = d.test(d.smallest_rw_max_test);
  return {{"RW_C is the RW_max of test 6",
           smallest.test == table().smallest_rw_max_test &&
               std::abs(smallest.rw_max.volume() - d.runs.rw_c.volume()) < 1e-9,
           fmt::format("smallest RW_max: test {} ({:.2f} m^3); RW_C {:.2f} m^3", smallest.test, smallest.rw_max.volume(),
                       d.runs.rw_c.volume())}};
}

std::vector<Claim> doe_claims() {
  auto on_doe = [](Outcomes (*f)(const DoeResult&)) {
    return [f](const PaperResults& r) { return f(*r.doe); };
  };
  return {{ClaimScope::kDoe, "Fig. 16", "", on_doe(largest_is_j_rp)},
          {ClaimScope::kDoe, "§4.2.2", "", on_doe(j_rp_negative)},
          {ClaimScope::kDoe, "Fig. 16", "", on_doe(j_h_not_negligible)},
          {ClaimScope::kDoe, "Fig. 16", "", on_doe(joint_alone_small)},
          {ClaimScope::kDoe, "Fig. 16", "", on_doe(third_order_weakest)},
          {ClaimScope::kDoe, "Fig. 15", "", on_doe(tests_1_6_lowest)},
          {ClaimScope::kDoe, "Fig. 15", "", on_doe(test_7_highest)},
          {ClaimScope::kDoe, "§4.2.2", "", on_doe(test_2_worst_sr)},
          {ClaimScope::kDoe, "§4.2.1",
           "another test's RW_max is smaller in our model, and RW_C is the intersection of several (docs/studies.md, docs/conventions.md)",
           on_doe(rw_c_is_test_6)}};
}

std::optional<double> slope(const OptimumResult& o, core::Joint joint, Locus locus = Locus::kPerRp) {
  const JointOptimum& j = o.of(joint);
  const auto& line = locus == Locus::kPerRp ? j.per_r_p.line : j.per_h.line;
  return line ? std::optional<double>(line->slope) : std::nullopt;
}

Outcomes slope_near_paper(const OptimumResult& o, core::Joint joint, Locus locus) {
  constexpr double kTolerance = 0.10;
  const Optimum paper = *table().optimum(joint);
  const auto ours = slope(o, joint, locus);
  const bool holds = ours && std::abs(*ours - paper.slope) <= kTolerance * paper.slope;
  return {{fmt::format("slope of D_{} ({}) within {:.0f} % of the paper's", core::display_name(joint),
                       locus == Locus::kPerRp ? "best h for each r_p" : "best r_p for each h", kTolerance * 100),
           holds,
           fmt::format("{} vs {:.3f} ({}); tolerance {:.0f} %", ours ? fmt::format("{:.3f}", *ours) : "none", paper.slope,
                       paper.line_source, kTolerance * 100)}};
}

// On the locus the optimum search followed.
Outcomes dr_flatter(const OptimumResult& o) {
  const auto followed = [&](core::Joint joint) {
    const auto& line = o.of(joint).line;
    return line ? line->slope : NAN;
  };
  const double sr = followed(core::Joint::kSR), dr = followed(core::Joint::kDR);
  return {{"D_DR is flatter than D_SR", dr < sr, fmt::format("DR {:.3f} < SR {:.3f}", dr, sr)}};
}

Outcomes dr_star_smaller(const OptimumResult& o) {
  const double sr = o.of(core::Joint::kSR).best.index, dr = o.of(core::Joint::kDR).best.index;
  return {{"DR* has the smaller optimal index", dr < sr, fmt::format("DR* {:.2f} mm < SR* {:.2f} mm", dr * 1e3, sr * 1e3)}};
}

// The optimum of a joint lies in the field, whose corners are that joint's tests.
Outcomes optimum_beats_tests(const PaperResults& r) {
  if (!r.doe) return {};
  constexpr double kSearchTolerance = 1e-4;  // m of index: the golden-section searches stop short
  Outcomes out;
  for (const JointOptimum& j : r.optimum->joints) {
    double best_test = INFINITY;
    for (const PlanTest& t : r.doe->tests) {
      if (t.robot.pulley.joint == j.joint) best_test = std::min(best_test, t.index);
    }
    const std::string name = core::display_name(j.joint);
    out.push_back({fmt::format("{}* is at least as good as every {} test of the plan", name, name),
                   j.best.index <= best_test + kSearchTolerance,
                   fmt::format("{}* {:.2f} mm, best {} test {:.2f} mm; tolerance {:.1f} mm", name, j.best.index * 1e3, name,
                               best_test * 1e3, kSearchTolerance * 1e3)});
  }
  return out;
}

std::vector<Claim> optimum_claims() {
  const auto slope_claim = [](core::Joint joint, Locus locus) {
    return [joint, locus](const PaperResults& r) { return slope_near_paper(*r.optimum, joint, locus); };
  };
  return {{ClaimScope::kOptimum, "eq. (17)",
           "the paper's 40/13 is the other locus of the same valley, the best r_p for each h (docs/studies.md)",
           slope_claim(core::Joint::kSR, Locus::kPerRp)},
          {ClaimScope::kOptimum, "eq. (17)", "", slope_claim(core::Joint::kSR, Locus::kPerH)},
          {ClaimScope::kOptimum, "eq. (18)", "", slope_claim(core::Joint::kDR, Locus::kPerRp)},
          {ClaimScope::kOptimum, "eq. (18)", "", slope_claim(core::Joint::kDR, Locus::kPerH)},
          {ClaimScope::kOptimum, "§4.3", "", [](const PaperResults& r) { return dr_flatter(*r.optimum); }},
          {ClaimScope::kOptimum, "Table 3", "", [](const PaperResults& r) { return dr_star_smaller(*r.optimum); }},
          {ClaimScope::kOptimum, "§4.3", "", optimum_beats_tests}};
}

Outcomes sr_less_sensitive(const YoungResult& y) {
  const double sr = y.of(core::Joint::kSR).band.relative_width, dr = y.of(core::Joint::kDR).band.relative_width;
  return {{"SR* is less sensitive to E than DR*", sr < dr,
           fmt::format("relative band width SR* {:.2f} % < DR* {:.2f} %", sr * 100, dr * 100)}};
}

Outcomes dr_below_for_every_e(const YoungResult& y) {
  const double sr_min = y.of(core::Joint::kSR).band.min, dr_max = y.of(core::Joint::kDR).band.max;
  return {{"DR* stays below SR* for every E", dr_max < sr_min,
           fmt::format("DR* max {:.2f} mm < SR* min {:.2f} mm", dr_max * 1e3, sr_min * 1e3)}};
}

// §5.2: below the crossing E_max gives the larger error, above it E_min; once along the path.
Outcomes single_inversion(const YoungResult& y) {
  Outcomes out;
  for (const PulleyYoung& p : y.pulleys) {
    const std::string name = core::display_name(p.pulley.joint) + "*";
    const auto& c = p.crossings.points;
    // The curves are (E_min, E_max): E_max above below the crossing means E_min - E_max goes from < 0 to > 0.
    const bool holds = c.size() == 1 && c.front().direction > 0;
    out.push_back({name + ": E_max gives the larger error low on the path, E_min above one crossing", holds,
                   fmt::format("{} crossing(s){}", c.size(),
                               c.empty() ? "" : fmt::format(", the first at {:.2f} m, direction {:+d}", c.front().s,
                                                            c.front().direction))});
  }
  return out;
}

Outcomes crossing_near_paper(const PulleyYoung& p) {
  constexpr double kTolerance = 0.2;  // m along the path
  const double paper = table().young_band(p.pulley.joint)->crossing;
  const std::string name = core::display_name(p.pulley.joint) + "*";
  const bool any = !p.crossings.points.empty();
  const double ours = any ? p.crossings.points.front().s : NAN;
  return {{fmt::format("{}: E_min and E_max cross near the paper's {:g} m", name, paper),
           any && std::abs(ours - paper) <= kTolerance,
           fmt::format("first crossing at {} m; tolerance {:g} m", any ? fmt::format("{:.2f}", ours) : "none", kTolerance)}};
}

std::vector<Claim> young_claims() {
  return {{ClaimScope::kYoung, "§5.1", "", [](const PaperResults& r) { return sr_less_sensitive(*r.young); }},
          {ClaimScope::kYoung, "§5.1", "", [](const PaperResults& r) { return dr_below_for_every_e(*r.young); }},
          {ClaimScope::kYoung, "§5.2", "", [](const PaperResults& r) { return single_inversion(*r.young); }},
          {ClaimScope::kYoung, "§5.2", "",
           [](const PaperResults& r) { return crossing_near_paper(r.young->of(core::Joint::kSR)); }},
          {ClaimScope::kYoung, "§5.2",
           "with a positive lower tension bound our DR* crossing lies 0.2 m further along the path (docs/studies.md)",
           [](const PaperResults& r) { return crossing_near_paper(r.young->of(core::Joint::kDR)); }}};
}

bool has_results(const PaperResults& r, ClaimScope scope) {
  switch (scope) {
    case ClaimScope::kSection3: return r.section3 != nullptr;
    case ClaimScope::kDoe: return r.doe != nullptr;
    case ClaimScope::kOptimum: return r.optimum != nullptr;
    case ClaimScope::kYoung: return r.young != nullptr;
  }
  return false;
}

}  // namespace

const std::vector<Claim>& claims() {
  static const std::vector<Claim> all = [] {
    std::vector<Claim> out;
    for (auto part : {section3_claims(), doe_claims(), optimum_claims(), young_claims()}) {
      out.insert(out.end(), part.begin(), part.end());
    }
    return out;
  }();
  return all;
}

std::vector<TestedClaim> test_claims(const PaperResults& results, ClaimScope scope) {
  std::vector<TestedClaim> out;
  if (!has_results(results, scope)) return out;
  for (const Claim& claim : claims()) {
    if (claim.scope != scope) continue;
    for (ClaimOutcome& outcome : claim.evaluate(results)) out.push_back({&claim, std::move(outcome)});
  }
  return out;
}

std::vector<TestedClaim> test_all_claims(const PaperResults& results) {
  std::vector<TestedClaim> out;
  for (ClaimScope scope : {ClaimScope::kSection3, ClaimScope::kDoe, ClaimScope::kOptimum, ClaimScope::kYoung}) {
    const std::vector<TestedClaim> part = test_claims(results, scope);
    out.insert(out.end(), part.begin(), part.end());
  }
  return out;
}

std::vector<TestedClaim> of_scope(const std::vector<TestedClaim>& claims, ClaimScope scope) {
  std::vector<TestedClaim> out;
  std::copy_if(claims.begin(), claims.end(), std::back_inserter(out),
               [scope](const TestedClaim& c) { return c.claim->scope == scope; });
  return out;
}

}  // namespace cdpr::paper
