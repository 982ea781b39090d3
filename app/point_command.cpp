#include "app/point_command.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <fmt/ranges.h>

#include <cmath>
#include <memory>

#include "core/cable/cable_geometry.hpp"
#include "core/three_cable/degm_problem.hpp"
#include "core/equilibrium/equilibrium_model.hpp"
#include "app/catenary_report.hpp"
#include "app/model_flags.hpp"
#include "app/point_json.hpp"
#include "app/point_text.hpp"
#include "app/rigid_point.hpp"
#include "studies/output/json_output.hpp"
#include "studies/text_input.hpp"

namespace cdpr::app {

namespace {

struct PointFlags {
  ModelFlags model;
  std::string at;
  bool json = false;
};

std::string format_lengths(const std::vector<double>& lengths) {
  std::string text;
  for (double l : lengths) text += fmt::format("{}{:.6f}", text.empty() ? "" : ", ", l);
  return text;
}

bool catenary(const core::EvaluationOptions& options) { return options.model.cable_shape == core::CableShape::kCatenary; }

// Every cable's catenary where a point mass rests at p.
std::vector<CatenaryReport> catenaries_at_point(const core::Robot& robot, const std::vector<int>& cables,
                                                    const std::vector<double>& L0, const core::Vec3& p, bool exact_dr) {
  return catenaries_at(robot, cables, L0, std::vector<core::Vec3>(cables.size(), p), exact_dr);
}

// The chosen set's catenaries (none for straight cables or where no set is feasible).
std::vector<CatenaryReport> chosen_catenaries(const core::Robot& robot, const core::EvaluationOptions& options,
                                                  const core::PointResult& point) {
  if (!catenary(options) || !point.feasible()) return {};
  const core::SetResult& c = point.chosen();
  const core::DegmProblem problem = core::make_degm_problem(robot, c.set, point.p_des, options.model);
  return catenaries_at_point(robot, {c.set.begin(), c.set.end()},
                             {problem.unstretched_length.begin(), problem.unstretched_length.end()}, c.p, problem.exact_dr);
}

// --cables all: the equilibrium of every cable (MODEL.md §8), no set chosen.
int print_every_cable(const core::EquilibriumModel& model, const core::Equilibrium& r, bool json, std::ostream& out) {
  const core::Robot& robot = model.robot();
  const core::EvaluationOptions& options = model.options();
  const core::Vec3& p_des = r.p_des;
  std::vector<int> slack, cables;
  for (int i : r.slack) slack.push_back(i + 1);
  for (int i = 0; i < robot.cable_count(); ++i) cables.push_back(i);
  std::vector<CatenaryReport> pulls;
  if (catenary(options) && r.status != core::SetStatus::kInaccessible) {
    std::vector<double> L0 = r.commanded;
    for (int i = 0; i < robot.cable_count(); ++i) L0[static_cast<std::size_t>(i)] += robot.length_offset(i);
    pulls = catenaries_at_point(robot, cables, L0, r.p, options.model.exact_dr && core::has_exact_equilibrium(robot));
  }
  if (json) {
    nlohmann::json doc = {{"cables", "all"},
                          {"p_des", {p_des.x(), p_des.y(), p_des.z()}},
                          {"status", core::to_string(r.status)},
                          {"feasible", r.feasible()},
                          {"p", {r.p.x(), r.p.y(), r.p.z()}},
                          {"error", studies::number_or_null(r.error)},
                          {"tensions", r.tensions},
                          {"slack", slack},
                          {"force_residual", studies::number_or_null(r.residual)},
                          {"iterations", r.iterations}};
    if (catenary(options)) doc["catenaries"] = catenaries_json(pulls);
    add_model_fields(robot, options, &doc);
    out << doc.dump(2) << '\n';
    return 0;
  }
  fmt::print(out, "{}\n", describe(robot, options));
  fmt::print(out, "p_des          {} m\n", format_point(p_des));
  fmt::print(out, "status         {}\n", core::to_string(r.status));
  fmt::print(out, "solved p       {} m\n", format_point(r.p));
  fmt::print(out, "error          {:.3f} mm\n", r.error * 1e3);
  fmt::print(out, "tensions       {} N\n", format_lengths(r.tensions));
  fmt::print(out, "slack cables   {}\n", slack.empty() ? "none" : fmt::format("{}", fmt::join(slack, ", ")));
  fmt::print(out, "force residual {:.1e} N after {} iterations\n", r.residual, r.iterations);
  if (catenary(options)) print_catenaries(pulls, out);
  return 0;
}

void print_candidates(const core::PointResult& point, bool catenary, std::ostream& out) {
  fmt::print(out, "candidates:\n  {:<6}{:<15}{:>11}  {:<34}{:<26}{:>5}  {}\n", "set", "status",
             "error mm", "p (m)", "tensions (N)", "iter", catenary ? "residual N" : "residual m");
  for (const core::SetResult& c : point.candidates) {
    fmt::print(out, "  {:<6}{:<15}{:>11.3f}  {:<34}{:<26}{:>5}  {:.1e}{}\n", core::set_label(c.set),
               core::to_string(c.status), c.error * 1e3, format_point(c.p),
               fmt::format("{:.1f}, {:.1f}, {:.1f}", c.tensions[0], c.tensions[1], c.tensions[2]),
               c.iterations, c.residual, c.pushing() ? "  pushing" : "");
  }
}

// The paper's three-cable model: every candidate set, the chosen one.
int print_three_cables(const core::EquilibriumModel& model, const core::Equilibrium& e, bool json, std::ostream& out) {
  const core::Robot& robot = model.robot();
  const core::EvaluationOptions& options = model.options();
  const core::Vec3& p_des = e.p_des;
  const core::PointResult point = core::candidate_point(e);

  // Lengths of every cable at p_des: what the standard model commands, and the extended model.
  std::vector<double> standard, extended;
  for (int i = 0; i < robot.cable_count(); ++i) {
    standard.push_back(core::standard_length<double>(robot.pulleys[i], robot.winches[i], p_des));
    const auto g = core::cable_geometry<double>(robot.mount(i), robot.pulley_of(i), p_des, options.model.exact_dr);
    extended.push_back(g.valid() ? g.L_TE : std::numeric_limits<double>::quiet_NaN());
  }

  const std::vector<CatenaryReport> pulls = chosen_catenaries(robot, options, point);
  if (json) {
    nlohmann::json doc = to_json(point);
    if (catenary(options)) doc["catenaries"] = catenaries_json(pulls);
    add_model_fields(robot, options, &doc);
    doc["solver"] = core::to_string(options.solver.kind);
    doc["strict"] = options.model.strict;
    doc["L_TS"] = standard;
    doc["L_TE_at_p_des"] = nlohmann::json::array();
    for (double l : extended) {
      doc["L_TE_at_p_des"].push_back(studies::number_or_null(l));
    }
    out << doc.dump(2) << '\n';
    return 0;
  }

  fmt::print(out, "{}\n", describe(robot, options));
  fmt::print(out, "p_des          {} m\n", format_point(p_des));
  fmt::print(out, "L_TS (IGM_S)   {} m\n", format_lengths(standard));
  fmt::print(out, "L_TE at p_des  {} m\n", format_lengths(extended));
  if (point.feasible()) {
    const core::SetResult& c = point.chosen();
    fmt::print(out, "set            {}\n", core::set_label(c.set));
    fmt::print(out, "solved p       {} m\n", format_point(c.p));
    fmt::print(out, "error          {:.3f} mm\n", c.error * 1e3);
    fmt::print(out, "tensions       {:.1f}, {:.1f}, {:.1f} N{}\n", c.tensions[0], c.tensions[1], c.tensions[2],
               c.pushing() ? "  PUSHING: a tension <= 0, a cable would go slack (--strict refuses such sets)" : "");
  } else {
    fmt::print(out, "no feasible set at p_des\n");
  }
  print_candidates(point, catenary(options), out);
  if (!pulls.empty()) print_catenaries(pulls, out);
  return 0;
}

int run_point(const PointFlags& flags, std::ostream& out) {
  const core::EquilibriumModel model = flags.model.equilibrium_model();
  const core::Equilibrium e = model.solve(core::Command{studies::parse_point(flags.at, "--at")});
  switch (model.kind()) {
    case core::EquilibriumKind::kThreeCables: return print_three_cables(model, e, flags.json, out);
    case core::EquilibriumKind::kEveryCable: return print_every_cable(model, e, flags.json, out);
    case core::EquilibriumKind::kRigidPlatform: return print_rigid_point(model, e, flags.json, out);
  }
  return 0;  // not reached: the switch is exhaustive
}

}  // namespace

std::function<int(std::ostream& out)> add_point_command(CLI::App& app) {
  auto flags = std::make_shared<PointFlags>();
  CLI::App* cmd = app.add_subcommand("point", "DEGM_E at one desired pose: solved pose, error, "
                                              "tensions, every candidate cable set");
  flags->model.add_to(*cmd);
  cmd->add_option("--at", flags->at, "desired pose X,Y,Z in m (negative values allowed)")
      ->required();
  cmd->add_flag("--json", flags->json, "machine-readable output (one JSON object)");
  return [flags, cmd](std::ostream& out) { return *cmd ? run_point(*flags, out) : -1; };
}

}  // namespace cdpr::app
