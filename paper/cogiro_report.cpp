// report.md of `cdpr study cogiro` and its log lines: the three answers with their numbers.
#include <fmt/format.h>
#include <fmt/os.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "paper/cogiro_output.hpp"
#include "paper/paper_plan.hpp"
#include "paper/paper_values.hpp"
#include "studies/volume/volume_output.hpp"

namespace cdpr::paper {

namespace {

// A value times `scale`, or "-" when it is not finite.
std::string num(double value, double scale = 1e3, int digits = 2) {
  return std::isfinite(value) ? fmt::format("{:.{}f}", value * scale, digits) : "-";
}

std::string yes_no(bool b) { return b ? "yes" : "no"; }

std::string range(const std::optional<double>& lo, const std::optional<double>& hi, double scale) {
  return lo && hi ? num(*lo, scale) + " to " + num(*hi, scale) : "-";
}

// R_V at a limit, or "-".
std::string rv_at(const std::vector<studies::LimitedVolume>& limits, std::size_t k) {
  return k < limits.size() ? fmt::format("{:.3f}", limits[k].R_V) : "-";
}

void configurations_section(std::ostream& out, const CogiroResult& result, const CogiroSettings& s) {
  const std::string p_limit = s.volume.limits.empty() ? "-" : studies::limit_key(s.volume.limits[s.volume.limits.size() / 2]);
  const std::string o_limit =
      s.volume.orientation_limits.empty() ? "-" : num(s.volume.orientation_limits[s.volume.orientation_limits.size() / 2], 1e3, 1);
  fmt::print(out, "## SR, DR and no pulleys\n\nSR and DR: h = {:g} mm, r_p = {:g} mm (the paper's §3 pulley); none: h = r_p = 0.\n\n",
             result.of(core::Joint::kSR).robot.pulley.lever_arm * 1e3, result.of(core::Joint::kSR).robot.pulley.radius * 1e3);
  fmt::print(out, "| pulleys | position index over RW_C (mm) | orientation index (mrad) | plane z = {:g} m: position error (mm) "
                  "| orientation error (mrad) | R_V({} m) | R_V({} mrad) |\n|---|---|---|---|---|---|---|\n",
             s.plane.z.value_or(NAN), p_limit, o_limit);
  for (const CogiroConfiguration& c : result.configurations) {
    const auto& o = c.plane.orientation;
    fmt::print(out, "| {} | {} | {} | {} | {} | {} | {} |\n", c.name, num(c.index.index), num(c.index.orientation_index, 1e3, 3),
               range(c.plane.min_error, c.plane.max_error, 1e3),
               o ? range(o->min, o->max, 1e3) : "-", rv_at(c.volume.limits, c.volume.limits.size() / 2),
               rv_at(c.volume.orientation_limits, c.volume.orientation_limits.size() / 2));
  }
  fmt::print(out, "\nPlane maps: ");
  for (const CogiroConfiguration& c : result.configurations) {
    const std::string j = core::to_string(c.robot.pulley.joint);
    fmt::print(out, "{0} [position]({1}/plane/plane_error.png), [orientation]({1}/plane/plane_orientation_error.png); ", c.name, j);
  }
  fmt::print(out, "R_V curves: [position](rv_position.png), [orientation](rv_orientation.png).\n\n");
}

void joints_row(std::ostream& out, const char* what, const CogiroAnswers::Joints& j, double scale, int digits) {
  fmt::print(out, "| {} | {} | {} | {} |\n", what, num(j.sr, scale, digits), num(j.dr, scale, digits), yes_no(j.dr_lower()));
}

void question_1(std::ostream& out, const CogiroAnswers& a, const OptimumResult& optimum) {
  fmt::print(out, "## 1. Does DR still beat SR?\n\nThe paper: DR pulleys give smaller errors than SR.\n\n"
                  "| | SR | DR | DR lower |\n|---|---|---|---|\n");
  joints_row(out, "position index, §3 pulleys (mm)", a.position, 1e3, 2);
  joints_row(out, "orientation index, §3 pulleys (mrad)", a.orientation, 1e3, 3);
  joints_row(out, "plan: mean of the joint's four tests, position (mm)", a.plan_position, 1e3, 2);
  joints_row(out, "plan: mean of the joint's four tests, orientation (mrad)", a.plan_orientation, 1e3, 3);
  joints_row(out, "best position index in the field (mm)", a.optimum, 1e3, 2);
  joints_row(out, "best orientation index on the map's nodes in the field (mrad)", a.optimum_orientation, 1e3, 3);
  fmt::print(out, "\nThe best pulleys in the field (the paper's Table 3 for CDPR4 in brackets):");
  for (const JointOptimum& j : optimum.joints) {
    const Optimum paper = *table().optimum(j.joint);
    fmt::print(out, " {} h = {:.1f} mm, r_p = {:.1f} mm ({:g}, {:g} mm);", core::display_name(j.joint), j.best.h * 1e3,
               j.best.r_p * 1e3, paper.h * 1e3, paper.r_p * 1e3);
  }
  fmt::print(out, "\n");
  const auto lower = [](const CogiroAnswers::Joints& j) { return j.dr_lower() ? "yes (DR lower)" : "no (SR lower)"; };
  fmt::print(out, "\nAnswer: at the §3 pulleys over RW_C, position {}, orientation {}; over the plan's tests, position {}, "
                  "orientation {}; at each joint's best pulley in the field, position {}, orientation {}.\n\n",
             lower(a.position), lower(a.orientation), lower(a.plan_position), lower(a.plan_orientation), lower(a.optimum),
             lower(a.optimum_orientation));
}

void question_2(std::ostream& out, const CogiroAnswers& a) {
  fmt::print(out, "## 2. Does the J x r_p interaction still dominate?\n\nThe paper: the largest effect is {}. "
                  "Effects by decreasing magnitude (mean at +1 minus mean at -1; [position](plan_effects.png), "
                  "[orientation](plan_orientation_effects.png)):\n\n| rank | position | mm | orientation | mrad |\n|---|---|---|---|---|\n",
             CogiroAnswers::kPaperDominant);
  for (std::size_t k = 0; k < a.position_ranking.size(); ++k) {
    const bool o = k < a.orientation_ranking.size();
    fmt::print(out, "| {} | {} | {} | {} | {} |\n", k + 1, a.position_ranking[k].label, num(a.position_ranking[k].value),
               o ? a.orientation_ranking[k].label : "-", o ? num(a.orientation_ranking[k].value, 1e3, 3) : "-");
  }
  fmt::print(out, "\nAnswer: position {} (largest {}), orientation {} (largest {}).\n\n", yes_no(a.joint_rp_dominates(a.position_ranking)),
             a.position_ranking.empty() ? "-" : a.position_ranking.front().label, yes_no(a.joint_rp_dominates(a.orientation_ranking)),
             a.orientation_ranking.empty() ? "-" : a.orientation_ranking.front().label);
}

std::string slope_text(const std::optional<sensitivity::OriginLineFit>& fit, std::size_t interior) {
  return fit ? fmt::format("{:.3f} (rms {:.1f} mm, {} minima)", fit->slope, fit->rms_residual * 1e3, interior)
             : fmt::format("none ({} interior minima)", interior);
}

void question_3(std::ostream& out, const CogiroAnswers& a) {
  fmt::print(out, "## 3. Is there a line of minima h = k r_p per joint?\n\nThe paper (CDPR4): one line per joint "
                  "(eqs. 17-18). Lines through the origin fitted to the interior minima of each map "
                  "(maps: optimum/index_map_sr.png, index_map_dr.png, orientation_map_sr.png, orientation_map_dr.png):\n\n"
                  "| map | joint | k, best h for each r_p | k, best r_p for each h | paper's k (CDPR4) |\n|---|---|---|---|---|\n");
  for (const auto& [what, lines] : {std::pair{"position", &a.position_lines}, std::pair{"orientation", &a.orientation_lines}}) {
    for (const CogiroLine& l : *lines) {
      fmt::print(out, "| {} | {} | {} | {} | {:.3f} |\n", what, core::display_name(l.joint), slope_text(l.per_r_p, l.interior_per_r_p),
                 slope_text(l.per_h, l.interior_per_h), l.paper_slope);
    }
  }
  fmt::print(out, "\n");
}

void tests_section(std::ostream& out, const CogiroResult& result) {
  const core::AxisBox& b = result.plan.rw_c;
  fmt::print(out, "## The plan's tests over RW_C\n\nRW_C, the largest box whose nodes are feasible for all eight tests, "
                  "= [{:.2f}, {:.2f}] x [{:.2f}, {:.2f}] x [{:.2f}, {:.2f}] m, {:.2f} m^3 "
                  "([position](plan_responses.png), [orientation](plan_orientation_responses.png)).\n\n"
                  "| test | J | h (mm) | r_p (mm) | index (mm) | +- (mm) | orientation index (mrad) | +- (mrad) |\n"
                  "|---|---|---|---|---|---|---|---|\n",
             b.min.x(), b.max.x(), b.min.y(), b.max.y(), b.min.z(), b.max.z(), b.volume());
  const doe::FactorialPlan& plan = result.experiment.plan.plan();
  std::vector<std::pair<int, std::size_t>> order;
  for (std::size_t run = 0; run < result.plan.runs.size(); ++run) order.emplace_back(paper_test_number(plan, run), run);
  std::sort(order.begin(), order.end());
  for (const auto& [test, run] : order) {
    const studies::RunResult& r = result.plan.runs[run];
    fmt::print(out, "| {} | {} | {:g} | {:g} | {} | {} | {} | {} |\n", test, core::display_name(r.robot.pulley.joint),
               r.robot.pulley.lever_arm * 1e3, r.robot.pulley.radius * 1e3, num(r.index.index), num(r.index.error, 1e3, 3),
               num(r.index.orientation_index, 1e3, 3), num(r.index.orientation_index_error, 1e3, 4));
  }
  fmt::print(out, "\n");
}

}  // namespace

void write_cogiro_report(const std::string& path, const CogiroResult& result, const CogiroSettings& settings,
                         double seconds) {
  const CogiroSettings s = resolved(settings);
  const CogiroAnswers a = cogiro_answers(result);
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  fmt::print(out, "# CoGiRo: the paper's questions on a rigid platform with eight cables\n\n"
                  "`cdpr study cogiro`{}: global index {}, RW_max at {:g} m, maps {} x {} over (r_p, h); {:.0f} s.\n\n",
             s.quick ? " --quick" : "", studies::describe(s.plan.index, true), s.plan.rw_max.spacing, s.n_rp, s.n_h, seconds);
  configurations_section(out, result, s);
  question_1(out, a, result.optimum);
  question_2(out, a);
  question_3(out, a);
  tests_section(out, result);
}

void log_answers(std::ostream& log, const CogiroAnswers& a) {
  fmt::print(log, "1. DR beats SR? position {} (SR {} mm, DR {} mm), orientation {} (SR {} mrad, DR {} mrad)\n",
             yes_no(a.position.dr_lower()), num(a.position.sr), num(a.position.dr), yes_no(a.orientation.dr_lower()),
             num(a.orientation.sr, 1e3, 3), num(a.orientation.dr, 1e3, 3));
  fmt::print(log, "2. J:r_p dominates? position {} (largest {}), orientation {} (largest {})\n",
             yes_no(a.joint_rp_dominates(a.position_ranking)),
             a.position_ranking.empty() ? "-" : a.position_ranking.front().label,
             yes_no(a.joint_rp_dominates(a.orientation_ranking)),
             a.orientation_ranking.empty() ? "-" : a.orientation_ranking.front().label);
  for (const CogiroLine& l : a.position_lines) {
    fmt::print(log, "3. {} line of minima: h = k r_p with k = {} (best h per r_p), {} (best r_p per h); paper {:.3f}\n",
               core::display_name(l.joint), slope_text(l.per_r_p, l.interior_per_r_p), slope_text(l.per_h, l.interior_per_h),
               l.paper_slope);
  }
}

}  // namespace cdpr::paper
