#include "paper/report.hpp"

#include <fmt/format.h>

#include <cmath>
#include <optional>

#include "paper/paper_values.hpp"

namespace cdpr::paper {

namespace {

using nlohmann::json;

std::string number(const json& v, double scale, int digits) {
  if (!v.is_number()) return "—";
  return fmt::format("{:.{}f}", v.get<double>() * scale, digits);
}

// | quantity | ours | paper | difference |
std::string row(const std::string& name, const json& ours, std::optional<double> paper, double scale, int digits,
                const std::string& unit) {
  std::string diff = "—";
  if (paper && ours.is_number()) {
    const double o = ours.get<double>();
    diff = *paper != 0.0 ? fmt::format("{:+.1f} %", 100.0 * (o - *paper) / *paper)
                         : fmt::format("{:+.{}f} {}", o * scale, digits, unit);
  }
  return fmt::format("| {} | {} {} | {} | {} |\n", name, number(ours, scale, digits), unit,
                     paper ? fmt::format("{:.{}f} {}", *paper * scale, digits, unit) : "not given", diff);
}

std::string header() { return "| quantity | ours | paper | difference |\n|---|---|---|---|\n"; }

std::string checks_list(const json& checks) {
  std::string out;
  for (const auto& c : checks) {
    out += fmt::format("- {} **{}**: {}\n", c["holds"].get<bool>() ? "✔" : "✘", c["check"].get<std::string>(),
                       c["detail"].get<std::string>());
  }
  return out;
}

// Every claim, with where the paper makes it and, for those `cdpr check` does not assert,
// why our reproduction differs.
std::string claims_list(const json& claims) {
  std::string out;
  for (const auto& c : claims) {
    out += fmt::format("- {} **{}** ({}): {}", c["holds"].get<bool>() ? "✔" : "✘", c["check"].get<std::string>(),
                       c["source"].get<std::string>(), c["detail"].get<std::string>());
    if (!c["asserted"].get<bool>()) out += fmt::format(". *Not asserted by `cdpr check`: {}.*", c["differs"].get<std::string>());
    out += "\n";
  }
  return out;
}

std::optional<double> paper_value(const json& node, const char* key) {
  if (node.contains("paper") && node["paper"].contains(key)) return node["paper"][key]["paper"].get<double>();
  return std::nullopt;
}

// Title, resolution and run time.
std::string intro_markdown(const json& summary) {
  std::string md;
  const json& settings = summary["settings"];
  md += "# cdpr: the paper, reproduced\n\n";
  md += fmt::format("Resolution: global index by {}, RW_max grid spacing {:g} m{}. "
                    "Model choices: `../shared/MODEL.md`. Every number below is in the summary.json of its "
                    "folder; the paper's values are those MODEL.md §7 lists.\n\n",
                    settings["index"]["description"].get<std::string>(), settings["rw_spacing"].get<double>(),
                    settings["quick"].get<bool>() ? " (**--quick**: reduced resolution, for a fast look)" : "");
  if (summary.contains("seconds")) md += fmt::format("Run time: {:.0f} s.\n\n", summary["seconds"].get<double>());

  return md;
}

// §3: paths, planes, volumes.
std::string section3_markdown(const json& summary) {
  std::string md;
  md += "## §3: pose errors along paths, on planes, as volumes (Fig. 9-14)\n\n";
  const json& s3 = summary["section3"];
  for (const auto& [name, c] : s3["configurations"].items()) {
    md += fmt::format("### {}\n\n", name);
    md += header();
    const json& path = c["path"];
    md += row("path length", path["path_length"], paper_value(path, "path_length"), 1, 2, "m");
    md += row("path: reached length (tension limit)", path["reached_length"], std::nullopt, 1, 2, "m");
    md += row("path: min error (Fig. 11)", path["min_error"], std::nullopt, 1e3, 1, "mm");
    md += row("path: max error (Fig. 11)", path["max_error"], std::nullopt, 1e3, 1, "mm");
    const json& plane = c["plane"];
    md += row(fmt::format("plane z = {:g} m: error at the centre (Fig. 12)", plane["z"].get<double>()), plane["centre_error"], paper_value(plane, "centre_error"), 1e3, 1, "mm");
    md += row("plane: min error", plane["min_error"], paper_value(plane, "min_error"), 1e3, 1, "mm");
    md += row("plane: max error", plane["max_error"], paper_value(plane, "max_error"), 1e3, 1, "mm");
    const json& volume = c["volume"];
    for (const auto& [limit, rv] : volume["R_V"].items()) {
      std::optional<double> paper;
      if (volume.contains("paper") && volume["paper"]["R_V"].contains(limit)) paper = volume["paper"]["R_V"][limit]["paper"].get<double>();
      md += row(fmt::format("R_V, limit {} m (Fig. 13)", limit), rv, paper, 1, 3, "");
    }
    md += fmt::format("\n![{0} path](section3/{0}/path/path_error.png) ![{0} plane](section3/{0}/plane/plane_error.png) "
                      "![{0} sets](section3/{0}/plane/plane_sets.png) ![{0} R_V](section3/{0}/volume/rv_curve.png)\n\n", name);
  }
  md += "Orderings the paper reports (Fig. 12, 13):\n\n" + checks_list(s3["checks"]) + "\n";
  md += "![Fig. 10](section3/fig10_path_errors.png) ![Fig. 11](section3/fig11_path_min_max.png) "
        "![Fig. 14](section3/fig14_rv_curves.png)\n\n";

  return md;
}

// §4.1-4.2: the plan.
std::string doe_markdown(const json& summary) {
  std::string md;
  const json& doe = summary["doe"];
  md += "## §4.1-4.2: the full-factorial plan (Table 2, Fig. 15-16)\n\n";
  md += "| test | joint | h mm | r_p mm | RW_max m³ | global index mm |\n|---|---|---|---|---|---|\n";
  for (const auto& run : doe["runs"]) {
    md += fmt::format("| {} | {} | {:g} | {:g} | {:.2f} | {:.2f} |\n", run["test"].get<int>(), run["joint"].get<std::string>(),
                      run["h"].get<double>() * 1e3, run["r_p"].get<double>() * 1e3, run["rw_max"]["volume"].get<double>(),
                      run["index"].get<double>() * 1e3);
  }
  md += "\n" + header();
  md += row("RW_C volume", doe["rw_c"]["volume"], paper_value(doe, "rw_c_volume"), 1, 2, "m³");
  md += row("test 1 global index", doe["paper"]["test_1_index"]["ours"], paper_value(doe, "test_1_index"), 1e3, 1, "mm");
  md += row("test 7 global index", doe["paper"]["test_7_index"]["ours"], paper_value(doe, "test_7_index"), 1e3, 1, "mm");
  md += fmt::format("\nEffects ({}):\n\n| effect | value mm |\n|---|---|\n", doe["effect_definition"].get<std::string>());
  for (const auto& [label, value] : doe["effects"].items()) md += fmt::format("| {} | {:+.2f} |\n", label, value.get<double>() * 1e3);
  md += "\n" + checks_list(doe["checks"]) + "\n![Fig. 15](doe/fig15_responses.png) ![Fig. 16](doe/fig16_effects.png)\n\n";

  return md;
}

// §4.3: lines and optima.
std::string optimum_markdown(const json& summary) {
  std::string md;
  const json& optimum = summary["optimum"];
  md += "## §4.3: optimal lines and pulleys (Fig. 17, Table 3)\n\n" + header();
  for (const core::Joint joint : {core::Joint::kSR, core::Joint::kDR}) {
    const json& line = optimum["lines"][core::to_string(joint)];
    const double paper = table().optimum(joint)->slope;
    const std::string d = "D_" + core::display_name(joint);
    md += row(d + " slope (h = slope r_p; best h for each r_p)", line["slope_per_r_p"], paper, 1, 3, "");
    md += row(d + " slope (best r_p for each h)", line["slope_per_h"], paper, 1, 3, "");
  }
  for (const char* name : {"sr", "dr"}) {
    const json& o = optimum["optima"][name];
    const std::string label = core::display_name(core::parse_joint(name)) + "*";
    md += row(label + " h", o["h"], o["paper"]["h"]["paper"].get<double>(), 1e3, 1, "mm");
    md += row(label + " r_p", o["r_p"], o["paper"]["r_p"]["paper"].get<double>(), 1e3, 1, "mm");
    md += row(label + " global index", o["index"], o["paper"]["index"]["paper"].get<double>(), 1e3, 2, "mm");
    if (o.contains("on_line")) {
      md += row(label + " index where the fitted line meets the field (the paper's method)", o["on_line"]["index"],
                o["paper"]["index"]["paper"].get<double>(), 1e3, 2, "mm");
    }
  }
  md += "\n![Fig. 17a](optimum/fig17_sr.png) ![Fig. 17b](optimum/fig17_dr.png)\n\n";

  return md;
}

// §5: Young's modulus.
std::string young_markdown(const json& summary) {
  std::string md;
  const json& young = summary["young"];
  const json& e = young["E"];
  md += fmt::format("## §5: Young's modulus, {:g}-{:g} GPa (Fig. 18-19)\n\n", e.front().get<double>() / 1e9,
                    e.back().get<double>() / 1e9) + header();
  for (const char* name : {"sr", "dr"}) {
    const json& y = young[name];
    const std::string label = core::display_name(core::parse_joint(name)) + "*";
    md += row(label + fmt::format(" (h {:.1f}, r_p {:.1f} mm) index at {:g} GPa", y["h"].get<double>() * 1e3,
                                  y["r_p"].get<double>() * 1e3, table().e_nominal / 1e9),
              y["nominal"], y["paper"]["nominal"]["paper"].get<double>(), 1e3, 2, "mm");
    md += row(label + " band minus", y["minus"], y["paper"]["minus"]["paper"].get<double>(), 1e3, 2, "mm");
    md += row(label + " band plus", y["plus"], y["paper"]["plus"]["paper"].get<double>(), 1e3, 2, "mm");
    md += row(label + " relative width", y["relative_width"], y["paper"]["relative_width"]["paper"].get<double>(), 100, 2, "%");
    if (y["paper"].contains("crossing")) {
      md += row(label + " E_min / E_max crossing along the path", y["paper"]["crossing"]["ours"],
                y["paper"]["crossing"]["paper"].get<double>(), 1, 2, "m");
    }
    md += fmt::format("| {} points excluded at some E | {} | — | — |\n", label, y["points_excluded_at_some_E"].get<std::size_t>());
  }
  md += "\n![Fig. 18](young/fig18.png) ![Fig. 19 SR*](young/fig19_sr.png) ![Fig. 19 DR*](young/fig19_dr.png)\n\n";

  return md;
}

// Every claim.
std::string claims_markdown(const json& summary) {
  std::string md;
  md += "## The paper's claims\n\nEach claim of the paper, tested on this run; `cdpr check` asserts the ones "
        "marked without a note.\n\n" + claims_list(summary["claims"]) + "\n";
  return md;
}

}  // namespace

std::string paper_report_markdown(const json& summary) {
  return intro_markdown(summary) + section3_markdown(summary) + doe_markdown(summary) + optimum_markdown(summary) +
         young_markdown(summary) + claims_markdown(summary);
}

}  // namespace cdpr::paper
