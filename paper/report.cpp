#include "paper/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <optional>

#include "paper/comparison.hpp"
#include "paper/paper_values.hpp"
#include "studies/index/index_settings.hpp"

namespace cdpr::paper {

namespace {

// How a row shows its numbers: times `scale`, with `digits` decimals, in `unit`.
struct Format {
  double scale;
  int digits;
  const char* unit;
};

constexpr Format kMetres{1, 2, "m"}, kMillimetres{1e3, 1, "mm"}, kFineMillimetres{1e3, 2, "mm"};
constexpr Format kCubicMetres{1, 2, "m³"}, kRatio{1, 3, ""}, kPercent{100, 2, "%"};

std::string number(std::optional<double> value, const Format& f) {
  if (!value) return "—";
  return fmt::format("{:.{}f}", *value * f.scale, f.digits);
}

std::string difference(const Comparison& c, const Format& f) {
  if (c.relative()) return fmt::format("{:+.1f} %", 100.0 * c.difference());
  return fmt::format("{:+.{}f} {}", c.difference() * f.scale, f.digits, f.unit);
}

// | quantity | ours | paper | difference |: "—" where we have no number, "not given" where
// the paper has none.
std::string row(const std::string& name, std::optional<double> ours, const std::optional<Comparison>& paper,
                const Format& f) {
  return fmt::format("| {} | {} {} | {} | {} |\n", name, number(ours, f), f.unit,
                     paper ? fmt::format("{:.{}f} {}", paper->paper * f.scale, f.digits, f.unit) : "not given",
                     paper && ours ? difference(*paper, f) : "—");
}

std::string row(const std::string& name, const Comparison& c, const Format& f) { return row(name, c.ours, c, f); }

std::string header() { return "| quantity | ours | paper | difference |\n|---|---|---|---|\n"; }

const char* mark(const TestedClaim& c) { return c.outcome.holds ? "✔" : "✘"; }

std::string checks_list(const std::vector<TestedClaim>& claims) {
  std::string out;
  for (const TestedClaim& c : claims) out += fmt::format("- {} **{}**: {}\n", mark(c), c.outcome.name, c.outcome.detail);
  return out;
}

// Every claim, with where the paper makes it and, for those `cdpr check` does not assert,
// why our reproduction differs.
std::string claims_list(const std::vector<TestedClaim>& claims) {
  std::string out;
  for (const TestedClaim& c : claims) {
    out += fmt::format("- {} **{}** ({}): {}", mark(c), c.outcome.name, c.claim->source, c.outcome.detail);
    if (!c.asserted()) out += fmt::format(". *Not asserted by `cdpr check`: {}.*", c.claim->differs);
    out += "\n";
  }
  return out;
}

// Title, resolution and run time.
std::string intro_markdown(const PaperReportInput& in) {
  std::string md;
  md += "# cdpr: the paper, reproduced\n\n";
  md += fmt::format("Resolution: global index by {}, RW_max grid spacing {:g} m{}. "
                    "Model choices: `../shared/MODEL.md`. Every number below is in the summary.json of its "
                    "folder; the paper's values are those MODEL.md §7 lists.\n\n",
                    studies::describe(in.resolution.index), in.resolution.rw_max.spacing,
                    in.quick ? " (**--quick**: reduced resolution, for a fast look)" : "");
  md += fmt::format("Run time: {:.0f} s.\n\n", in.seconds);
  return md;
}

// One robot of §3: its path, plane and volumes.
std::string configuration_markdown(const Section3Configuration& c) {
  std::string md = fmt::format("### {}\n\n", c.name) + header();
  const studies::PathSummary& path = c.path;
  md += row("path length", path.path_length, path_length_beside_paper(c.robot, path), kMetres);
  md += row("path: reached length (tension limit)", path.reached_length, std::nullopt, kMetres);
  md += row("path: min error (Fig. 11)", path.min_error, std::nullopt, kMillimetres);
  md += row("path: max error (Fig. 11)", path.max_error, std::nullopt, kMillimetres);
  const studies::PlaneSummary& plane = c.plane;
  const PlaneBesidePaper paper = plane_beside_paper(c.robot, plane);
  md += row(fmt::format("plane z = {:g} m: error at the centre (Fig. 12)", plane.z), plane.centre_error,
            paper.centre_error, kMillimetres);
  md += row("plane: min error", plane.min_error, paper.min_error, kMillimetres);
  md += row("plane: max error", plane.max_error, paper.max_error, kMillimetres);
  for (const studies::LimitedVolume& v : c.volume.limits) {
    md += row(fmt::format("R_V, limit {:g} m (Fig. 13)", v.limit), v.R_V, rv_beside_paper(c.robot, v), kRatio);
  }
  md += fmt::format("\n![{0} path](section3/{0}/path/path_error.png) ![{0} plane](section3/{0}/plane/plane_error.png) "
                    "![{0} sets](section3/{0}/plane/plane_sets.png) ![{0} R_V](section3/{0}/volume/rv_curve.png)\n\n",
                    c.name);
  return md;
}

// §3: paths, planes, volumes; the robots by name, as summary.json lists them.
std::string section3_markdown(const PaperReportInput& in) {
  std::vector<const Section3Configuration*> by_name;
  for (const Section3Configuration& c : in.results.section3->configurations) by_name.push_back(&c);
  std::sort(by_name.begin(), by_name.end(), [](const auto* a, const auto* b) { return a->name < b->name; });
  std::string md = "## §3: pose errors along paths, on planes, as volumes (Fig. 9-14)\n\n";
  for (const Section3Configuration* c : by_name) md += configuration_markdown(*c);
  md += "Orderings the paper reports (Fig. 12, 13):\n\n" + checks_list(of_scope(in.claims, ClaimScope::kSection3)) + "\n";
  md += "![Fig. 10](section3/fig10_path_errors.png) ![Fig. 11](section3/fig11_path_min_max.png) "
        "![Fig. 14](section3/fig14_rv_curves.png)\n\n";
  return md;
}

// §4.1-4.2: the plan.
std::string doe_markdown(const PaperReportInput& in) {
  const DoeResult& doe = *in.results.doe;
  std::string md = "## §4.1-4.2: the full-factorial plan (Table 2, Fig. 15-16)\n\n";
  md += "| test | joint | h mm | r_p mm | RW_max m³ | global index mm |\n|---|---|---|---|---|---|\n";
  for (const PlanTest& t : doe.tests) {
    md += fmt::format("| {} | {} | {:g} | {:g} | {:.2f} | {:.2f} |\n", t.test, core::to_string(t.robot.pulley.joint),
                      t.robot.pulley.lever_arm * 1e3, t.robot.pulley.radius * 1e3, t.rw_max.volume(), t.index * 1e3);
  }
  const DoeBesidePaper paper = doe_beside_paper(doe);
  md += "\n" + header();
  md += row("RW_C volume", paper.rw_c_volume, kCubicMetres);
  md += row("test 1 global index", paper.test_1_index, kMillimetres);
  md += row("test 7 global index", paper.test_7_index, kMillimetres);
  md += fmt::format("\nEffects ({}):\n\n| effect | value mm |\n|---|---|\n", doe::kEffectDefinition);
  for (const auto& [label, value] : doe.effects) md += fmt::format("| {} | {:+.2f} |\n", label, value * 1e3);
  md += "\n" + checks_list(of_scope(in.claims, ClaimScope::kDoe)) +
        "\n![Fig. 15](doe/fig15_responses.png) ![Fig. 16](doe/fig16_effects.png)\n\n";
  return md;
}

// A slope beside the paper's; without a fitted line, the paper's alone.
std::string slope_row(const std::string& name, const std::optional<Comparison>& slope, core::Joint joint) {
  if (slope) return row(name, *slope, kRatio);
  return row(name, std::nullopt, Comparison{0.0, table().optimum(joint)->slope, ""}, kRatio);
}

std::string optimum_rows(const JointOptimum& j) {
  const OptimumBesidePaper paper = optimum_beside_paper(j);
  const std::string label = core::display_name(j.joint) + "*";
  std::string md = row(label + " h", paper.h, kMillimetres);
  md += row(label + " r_p", paper.r_p, kMillimetres);
  md += row(label + " global index", paper.index, kFineMillimetres);
  if (paper.line_in_field_index) {
    md += row(label + " index where the fitted line meets the field (the paper's method)", *paper.line_in_field_index,
              kFineMillimetres);
  }
  return md;
}

// §4.3: lines and optima.
std::string optimum_markdown(const PaperReportInput& in) {
  const OptimumResult& optimum = *in.results.optimum;
  std::string md = "## §4.3: optimal lines and pulleys (Fig. 17, Table 3)\n\n" + header();
  for (const core::Joint joint : {core::Joint::kSR, core::Joint::kDR}) {
    const LinesBesidePaper lines = lines_beside_paper(optimum.of(joint));
    const std::string d = "D_" + core::display_name(joint);
    md += slope_row(d + " slope (h = slope r_p; best h for each r_p)", lines.per_r_p, joint);
    md += slope_row(d + " slope (best r_p for each h)", lines.per_h, joint);
  }
  for (const core::Joint joint : {core::Joint::kSR, core::Joint::kDR}) md += optimum_rows(optimum.of(joint));
  md += "\n![Fig. 17a](optimum/fig17_sr.png) ![Fig. 17b](optimum/fig17_dr.png)\n\n";
  return md;
}

std::string young_rows(const PulleyYoung& p) {
  const YoungBesidePaper paper = young_beside_paper(p);
  const std::string label = core::display_name(p.pulley.joint) + "*";
  std::string md = row(label + fmt::format(" (h {:.1f}, r_p {:.1f} mm) index at {:g} GPa", p.pulley.lever_arm * 1e3,
                                           p.pulley.radius * 1e3, table().e_nominal / 1e9),
                       paper.nominal, kFineMillimetres);
  md += row(label + " band minus", paper.minus, kFineMillimetres);
  md += row(label + " band plus", paper.plus, kFineMillimetres);
  md += row(label + " relative width", paper.relative_width, kPercent);
  if (paper.crossing) md += row(label + " E_min / E_max crossing along the path", *paper.crossing, kMetres);
  md += fmt::format("| {} points excluded at some E | {} | — | — |\n", label, p.excluded_at_some_e);
  return md;
}

// §5: Young's modulus.
std::string young_markdown(const PaperReportInput& in) {
  const YoungResult& young = *in.results.young;
  std::string md = fmt::format("## §5: Young's modulus, {:g}-{:g} GPa (Fig. 18-19)\n\n", young.e_values.front() / 1e9,
                               young.e_values.back() / 1e9) + header();
  for (const core::Joint joint : {core::Joint::kSR, core::Joint::kDR}) md += young_rows(young.of(joint));
  md += "\n![Fig. 18](young/fig18.png) ![Fig. 19 SR*](young/fig19_sr.png) ![Fig. 19 DR*](young/fig19_dr.png)\n\n";
  return md;
}

// Every claim.
std::string claims_markdown(const PaperReportInput& in) {
  return "## The paper's claims\n\nEach claim of the paper, tested on this run; `cdpr check` asserts the ones "
         "marked without a note.\n\n" + claims_list(in.claims) + "\n";
}

}  // namespace

std::string paper_report_markdown(const PaperReportInput& in) {
  return intro_markdown(in) + section3_markdown(in) + doe_markdown(in) + optimum_markdown(in) + young_markdown(in) +
         claims_markdown(in);
}

}  // namespace cdpr::paper
