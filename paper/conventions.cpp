#include "paper/conventions.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

#include "core/robot/frame.hpp"
#include "engine/stage_cache.hpp"
#include "paper/comparison.hpp"
#include "paper/conventions_codec.hpp"
#include "paper/doe_study.hpp"
#include "paper/paper_study.hpp"
#include "paper/paper_values.hpp"
#include "paper/section3.hpp"
#include "paper/young_study.hpp"

namespace cdpr::paper {

using studies::StudyContext;

std::string Convention::label() const {
  return fmt::format("tension {}, limits at the {} pose, RW_max {}, winches at {:g} m, locus {}",
                     strict ? "> 0" : "unbounded below", core::to_string(tension_check), core::to_string(rw_shape),
                     winch_z, to_string(locus));
}

bool Convention::physically_sound() const { return strict && tension_check == core::TensionCheck::kSolvedPose; }

bool Convention::within_contract() const { return winch_z == 0.0 && tension_check == core::TensionCheck::kSolvedPose; }

std::vector<Convention> all_conventions(const ConventionsSettings& settings) {
  std::vector<Convention> out;
  for (bool strict : {false, true}) {
    for (core::TensionCheck check : {core::TensionCheck::kSolvedPose, core::TensionCheck::kDesiredPose}) {
      for (core::BoxShape shape : {core::BoxShape::kFree, core::BoxShape::kCentred, core::BoxShape::kCentredSquare}) {
        for (double z : settings.winch_heights) {
          for (Locus locus : {Locus::kPerRp, Locus::kPerH}) out.push_back({strict, check, shape, z, locus});
        }
      }
    }
  }
  return out;
}

std::optional<double> HeadlineNumber::difference() const {
  if (!paper) return std::nullopt;
  return difference_to_paper(ours, *paper);
}

const ConventionRow* ConventionsResult::best(bool (Convention::*keep)() const) const {
  for (const ConventionRow& row : rows) {
    if (!keep || (row.convention.*keep)()) return &row;
  }
  return nullptr;
}

namespace {

// The section-3 studies of one combination, at the study's resolution.
Section3Settings section3_at(const ConventionsSettings& s) {
  Section3Settings out;
  out.path_spacing = s.path_spacing;
  out.plane.n = s.plane_n;
  out.volume.spacing = s.volume_spacing;
  out.volume.convergence_check = false;
  out.volume.write_csv = false;
  out.write = false;
  return out;
}

}  // namespace

void validate(const StudyContext& ctx, const ConventionsSettings& settings) {
  if (settings.winch_heights.empty()) throw std::invalid_argument("conventions: give at least one winch height");
  double lowest_pulley = ctx.robot.pulleys.front().z();
  for (const core::Vec3& a : ctx.robot.pulleys) lowest_pulley = std::min(lowest_pulley, a.z());
  for (double z : settings.winch_heights) {
    if (!std::isfinite(z) || z < 0.0 || !(z < lowest_pulley)) {
      throw std::invalid_argument(fmt::format("--winch-heights: {} m must be in [0, {}) m (below the pulleys)", z,
                                              lowest_pulley));
    }
  }
  OptimumSettings optimum;
  optimum.index = settings.index;
  optimum.rw_max = {settings.rw_spacing, core::BoxShape::kFree, settings.rw_search};
  optimum.n_rp = optimum.n_h = settings.n_map;
  validate(ctx, optimum);
  YoungSettings young;
  young.n_e = settings.n_e;
  young.index = settings.index;
  young.rw_max = optimum.rw_max;
  validate(ctx, young);
  if (settings.plane_n < 2) throw std::invalid_argument(fmt::format("--plane-n = {} must be at least 2", settings.plane_n));
  validate(ctx, section3_at(settings));  // the paths, the plane and the volume grid, before any work
}

namespace {

// The context of one model combination: its robot and options, an in-memory stage cache
// (the map is shared by the two loci), no log, its own checkpoint folder.
StudyContext combination_context(const StudyContext& ctx, const Convention& c, const std::string& dir) {
  core::Robot robot = ctx.robot;
  if (c.winch_z != core::Frame(robot).floor()) {
    robot.floor = core::Frame(robot).floor();
    for (core::Vec3& w : robot.winches) w.z() = c.winch_z;
  }
  StudyContext out = ctx.with_robot(robot).in(dir);
  out.options.model.strict = c.strict;
  out.options.model.tension_check = c.tension_check;
  out.stages = std::make_shared<engine::StageCache>("", false);
  out.log = nullptr;
  return out;
}

void add_section3(const Section3Result& s3, std::vector<HeadlineNumber>* out) {
  for (const Section3Configuration& c : s3.configurations) {
    const std::string name = fmt::format("{}_{}", c.robot.name, core::display_name(c.robot.pulley.joint));
    out->push_back({"Fig. 11 " + name + " path max (m)", c.path.max_error.value_or(NAN), std::nullopt});
    if (const auto fig12 = table().fig12(c.robot.name, c.robot.pulley.joint); fig12 && c.plane.min_error) {
      out->push_back({"Fig. 12 " + name + " centre (m)", *c.plane.centre_error, fig12->centre});
      out->push_back({"Fig. 12 " + name + (fig12->extreme_is_maximum ? " max (m)" : " min (m)"),
                      fig12->extreme_is_maximum ? *c.plane.max_error : *c.plane.min_error, fig12->extreme});
    }
    for (const studies::LimitedVolume& v : c.volume.limits) {
      out->push_back({fmt::format("Fig. 13 {} R_V({:g})", name, v.limit), v.R_V,
                      table().fig13_rv(c.robot.name, c.robot.pulley.joint, v.limit)});
    }
  }
}

void add_plan(const DoeResult& doe, const OptimumResult& optimum, const YoungResult& young,
              std::vector<HeadlineNumber>* out) {
  const PaperTable& t = table();
  out->push_back({"RW_C volume (m^3)", doe.runs.rw_c.volume(), t.rw_c_volume});
  out->push_back({"Table 2 test 1 index (m)", doe.test(1).index, t.test_1_index});
  out->push_back({"Table 2 test 7 index (m)", doe.test(7).index, t.test_7_index});
  for (const JointOptimum& j : optimum.joints) {
    const std::string name = core::display_name(j.joint);
    const Optimum paper = *t.optimum(j.joint);
    out->push_back({"Fig. 17 D_" + name + " slope", j.line ? j.line->slope : NAN, paper.slope});
    out->push_back({"Table 3 " + name + "* h (m)", j.best.h, paper.h});
    out->push_back({"Table 3 " + name + "* r_p (m)", j.best.r_p, paper.r_p});
    out->push_back({"Table 3 " + name + "* index (m)", j.best.index, paper.index});
  }
  for (const PulleyYoung& p : young.pulleys) {
    const std::string name = core::display_name(p.pulley.joint) + "*";
    const YoungBand paper = *t.young_band(p.pulley.joint);
    out->push_back({"Fig. 18 " + name + " relative width", p.band.relative_width, paper.relative_width()});
    out->push_back({"Fig. 19 " + name + " crossing (m)", p.crossings.points.empty() ? NAN : p.crossings.points.front().s,
                    paper.crossing});
  }
}

double rms_distance(const std::vector<HeadlineNumber>& numbers) {
  double sum = 0.0;
  std::size_t n = 0;
  for (const HeadlineNumber& x : numbers) {
    const auto d = x.difference();
    if (!d) continue;
    sum += std::isfinite(*d) ? *d * *d : 1.0;  // a number we could not compute counts as 100 % off
    ++n;
  }
  return n ? std::sqrt(sum / static_cast<double>(n)) : NAN;
}

std::vector<ClaimOutcome> every_claim(const PaperResults& results) {
  std::vector<ClaimOutcome> out;
  for (TestedClaim& c : test_all_claims(results)) out.push_back(std::move(c.outcome));
  return out;
}

// The numbers of §4-5 when their studies cannot run: unknown, so counted as 100 % off.
void add_missing_plan(std::vector<HeadlineNumber>* out) {
  const PaperTable& t = table();
  out->push_back({"RW_C volume (m^3)", NAN, t.rw_c_volume});
  out->push_back({"Table 2 test 1 index (m)", NAN, t.test_1_index});
  out->push_back({"Table 2 test 7 index (m)", NAN, t.test_7_index});
  for (core::Joint joint : {core::Joint::kSR, core::Joint::kDR}) {
    const std::string name = core::display_name(joint);
    const Optimum paper = *t.optimum(joint);
    out->push_back({"Fig. 17 D_" + name + " slope", NAN, paper.slope});
    out->push_back({"Table 3 " + name + "* h (m)", NAN, paper.h});
    out->push_back({"Table 3 " + name + "* r_p (m)", NAN, paper.r_p});
    out->push_back({"Table 3 " + name + "* index (m)", NAN, paper.index});
  }
  for (core::Joint joint : {core::Joint::kSR, core::Joint::kDR}) {
    const std::string name = core::display_name(joint) + "*";
    out->push_back({"Fig. 18 " + name + " relative width", NAN, t.young_band(joint)->relative_width()});
    out->push_back({"Fig. 19 " + name + " crossing (m)", NAN, t.young_band(joint)->crossing});
  }
}

// Both loci when the plan cannot run: §3's numbers, the rest unknown, and why.
std::vector<ConventionRow> rows_without_plan(Convention c, const Section3Result& section3, const std::string& why) {
  std::vector<ConventionRow> rows;
  for (Locus locus : {Locus::kPerRp, Locus::kPerH}) {
    c.locus = locus;
    ConventionRow row{c, {}, 0, 0.0, {}, why};
    add_section3(section3, &row.numbers);
    add_missing_plan(&row.numbers);
    row.distance = rms_distance(row.numbers);
    row.claims = every_claim({&section3, nullptr, nullptr, nullptr});
    rows.push_back(std::move(row));
  }
  return rows;
}

// The two rows (loci) of one model combination.
std::vector<ConventionRow> run_combination(const StudyContext& ctx, const ConventionsSettings& s, Convention c) {
  const StudyContext run = combination_context(ctx, c, ctx.out_dir + "/.work");
  const Section3Result section3 = run_section3(run, section3_at(s));
  const studies::ExperimentSettings index{s.index, {s.rw_spacing, c.rw_shape, s.rw_search}};
  std::optional<DoeResult> plan;
  try {
    plan.emplace(run_paper_doe(run, index));
  } catch (const std::invalid_argument& e) {  // a test without a feasible box: a result, not a crash
    return rows_without_plan(c, section3, e.what());
  }
  const DoeResult& doe = *plan;
  std::vector<ConventionRow> rows;
  for (Locus locus : {Locus::kPerRp, Locus::kPerH}) {
    OptimumSettings optimum_at = optimum_settings(index);
    optimum_at.n_rp = optimum_at.n_h = s.n_map;
    optimum_at.locus = locus;
    const OptimumResult optimum = run_optimum(run, optimum_at);
    YoungSettings young_at = young_settings(index, optimum);
    young_at.n_e = s.n_e;
    const YoungResult young = run_young(run, young_at);
    c.locus = locus;
    ConventionRow row{c, {}, doe.smallest_rw_max_test, 0.0, {}, {}};
    add_section3(section3, &row.numbers);
    add_plan(doe, optimum, young, &row.numbers);
    row.distance = rms_distance(row.numbers);
    row.claims = every_claim({&section3, &doe, &optimum, &young});
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<std::string> never_reproduced(const std::vector<ConventionRow>& rows) {
  std::map<std::string, bool> reproduced;
  for (const ConventionRow& row : rows) {
    for (const ClaimOutcome& c : row.claims) reproduced[c.name] = reproduced[c.name] || c.holds;
  }
  std::vector<std::string> out;
  for (const auto& [name, ever] : reproduced) {
    if (!ever) out.push_back(name);
  }
  return out;
}

std::string settings_key(const ConventionsSettings& s) {
  return fmt::format("index {} rw {} {} map {} e {} plane {} path {} volume {}", studies::index_key({}, s.index), s.rw_spacing,
                     studies::to_string(s.rw_search), s.n_map, s.n_e,
                     s.plane_n, s.path_spacing, s.volume_spacing);
}

}  // namespace

ConventionsResult run_conventions(const StudyContext& ctx, const ConventionsSettings& settings) {
  validate(ctx, settings);
  ConventionsResult result;
  const std::vector<Convention> all = all_conventions(settings);
  for (std::size_t i = 0; i < all.size(); i += 2) {  // the two loci of a model combination together
    const Convention& c = all[i];
    const std::string name = fmt::format("conventions/{}", c.label());
    const auto rows = ctx.stage<std::vector<ConventionRow>>(
        name, settings_key(settings), [&] { return run_combination(ctx, settings, c); });
    if (ctx.log) fmt::print(*ctx.log, "{}: distance {:.3f} (locus per_r_p), {:.3f} (per_h)\n", c.label(), rows[0].distance, rows[1].distance);
    result.rows.insert(result.rows.end(), rows.begin(), rows.end());
  }
  std::stable_sort(result.rows.begin(), result.rows.end(),
                   [](const ConventionRow& a, const ConventionRow& b) { return a.distance < b.distance; });
  result.claims_never_reproduced = never_reproduced(result.rows);
  return result;
}

}  // namespace cdpr::paper
