#include <fmt/format.h>

#include <cmath>
#include <map>

#include "paper/conventions_output.hpp"

namespace cdpr::paper {

namespace {

// The numbers the tables show, by name.
const std::vector<std::string>& shown_numbers() {
  static const std::vector<std::string> names = {
      "RW_C volume (m^3)",          "Fig. 12 cdpr3_SR centre (m)",  "Fig. 13 cdpr4_SR R_V(0.05)",
      "Fig. 17 D_SR slope",         "Fig. 17 D_DR slope",           "Table 3 SR* index (m)",
      "Table 3 DR* index (m)",      "Fig. 18 SR* relative width",   "Fig. 18 DR* relative width"};
  return names;
}

double value_of(const ConventionRow& row, const std::string& name) {
  for (const HeadlineNumber& x : row.numbers) {
    if (x.name == name) return x.ours;
  }
  return NAN;
}

std::optional<double> paper_of(const ConventionRow& row, const std::string& name) {
  for (const HeadlineNumber& x : row.numbers) {
    if (x.name == name) return x.paper;
  }
  return std::nullopt;
}

std::string table_header() {
  std::string md = "| rank | tension > 0 | limits at | RW_max | winches (m) | locus | distance |";
  std::string rule = "|---|---|---|---|---|---|---|";
  for (const std::string& name : shown_numbers()) md += " " + name + " |", rule += "---|";
  return md + "\n" + rule + "\n";
}

std::string table_row(std::size_t rank, const ConventionRow& r) {
  const Convention& c = r.convention;
  std::string md = fmt::format("| {} | {} | {} | {} | {:g} | {} | {:.3f} |", rank, c.strict ? "yes" : "no",
                               core::to_string(c.tension_check), core::to_string(c.rw_shape), c.winch_z,
                               to_string(c.locus), r.distance);
  for (const std::string& name : shown_numbers()) md += fmt::format(" {:.4g} |", value_of(r, name));
  return md + "\n";
}

std::string paper_row(const ConventionRow& any) {
  std::string md = "| paper | | | | | | |";
  for (const std::string& name : shown_numbers()) {
    const auto p = paper_of(any, name);
    md += p ? fmt::format(" {:.4g} |", *p) : " — |";
  }
  return md + "\n";
}

std::string ranked_table(const ConventionsResult& result, std::size_t shown) {
  std::string md = table_header();
  for (std::size_t i = 0; i < result.rows.size() && i < shown; ++i) md += table_row(i + 1, result.rows[i]);
  if (!result.rows.empty()) md += paper_row(result.rows.front());
  return md;
}

std::string best_lines(const ConventionsResult& result) {
  std::string md;
  const auto line = [&](const char* what, const ConventionRow* row) {
    if (!row) return;
    std::size_t rank = 1 + static_cast<std::size_t>(row - result.rows.data());
    md += fmt::format("- {}: rank {}, **{}**, distance {:.3f}.\n", what, rank, row->convention.label(), row->distance);
  };
  line("Closest to the paper", result.best());
  line("Closest among the physically sound (no pushing cable, limits where the platform is)",
       result.best(&Convention::physically_sound));
  line("Closest within MODEL.md (winches at the floor, limits at the solved pose)", result.best(&Convention::within_contract));
  return md;
}

// Mean distance and shown numbers at each level of each switch.
std::string effects_table(const ConventionsResult& result) {
  std::string md;
  const std::vector<std::pair<std::string, std::function<std::string(const Convention&)>>> switches = {
      {"tension lower bound", [](const Convention& c) { return std::string(c.strict ? "> 0" : "none"); }},
      {"tension limits checked at", [](const Convention& c) { return core::to_string(c.tension_check); }},
      {"RW_max shape", [](const Convention& c) { return core::to_string(c.rw_shape); }},
      {"winch height (m)", [](const Convention& c) { return fmt::format("{:g}", c.winch_z); }},
      {"locus of minima", [](const Convention& c) { return to_string(c.locus); }}};
  md += "| choice | level | mean distance |";
  std::string rule = "|---|---|---|";
  for (const std::string& name : shown_numbers()) md += " " + name + " |", rule += "---|";
  md += "\n" + rule + "\n";
  for (const auto& [name, level_of] : switches) {
    std::map<std::string, std::vector<const ConventionRow*>> by_level;
    for (const ConventionRow& row : result.rows) by_level[level_of(row.convention)].push_back(&row);
    for (const auto& [level, rows] : by_level) {
      double distance = 0.0;
      for (const ConventionRow* r : rows) distance += r->distance;
      md += fmt::format("| {} | {} | {:.3f} |", name, level, distance / static_cast<double>(rows.size()));
      for (const std::string& number : shown_numbers()) {
        double sum = 0.0;  // over the combinations whose plan could run
        std::size_t n = 0;
        for (const ConventionRow* r : rows) {
          if (std::isfinite(value_of(*r, number))) sum += value_of(*r, number), ++n;
        }
        md += n ? fmt::format(" {:.4g} |", sum / static_cast<double>(n)) : " — |";
      }
      md += "\n";
    }
  }
  return md;
}

std::string failures(const ConventionsResult& result) {
  std::map<std::string, std::size_t> why;
  for (const ConventionRow& row : result.rows) {
    if (!row.failure.empty()) ++why[row.failure];
  }
  std::string md;
  for (const auto& [what, count] : why) md += fmt::format("- {} combinations could not run §4-5: {}.\n", count, what);
  return md.empty() ? md : md + "\n";
}

}  // namespace

std::string conventions_report_markdown(const ConventionsResult& result, const ConventionsSettings& s) {
  std::string md = "# The paper's conventions, measured\n\n";
  md += fmt::format("{} combinations of the choices the paper leaves open, each run at reduced resolution (index: {}, "
                    "RW_max grid {:g} m, map {} x {}, {} values of E, plane {} x {}, cells {:g} m). The distance is the "
                    "root mean square over the {} numbers the paper gives of (ours − paper) / paper (ours − paper "
                    "where the paper gives 0). Every number is in `summary.json` and `conventions.csv`.\n\n",
                    result.rows.size(), studies::describe(s.index), s.rw_spacing, s.n_map, s.n_map, s.n_e, s.plane_n, s.plane_n,
                    s.volume_spacing,
                    result.rows.empty() ? 0 : std::count_if(result.rows.front().numbers.begin(), result.rows.front().numbers.end(),
                                                            [](const HeadlineNumber& x) { return x.paper.has_value(); }));
  md += best_lines(result) + "\n";
  md += "## The closest combinations\n\n" + ranked_table(result, 12) + "\n![distances](conventions_distance.png)\n\n";
  md += "## What each choice moves\n\nMean over the combinations at each level (the numbers: over those whose "
        "plan could run; a combination where a test has no feasible RW_max of the shape asked counts every number "
        "of §4-5 as 100 % off in its distance).\n\n" + effects_table(result) + "\n";
  md += failures(result);
  md += "## The paper's claims that no combination reproduces\n\n";
  if (result.claims_never_reproduced.empty()) md += "None.\n";
  for (const std::string& name : result.claims_never_reproduced) md += "- " + name + "\n";
  return md;
}

}  // namespace cdpr::paper
