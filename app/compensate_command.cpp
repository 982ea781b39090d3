#include "app/compensate_command.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "app/compensate_every_cable.hpp"
#include "app/correction_table_command.hpp"
#include "app/model_flags.hpp"
#include "app/point_json.hpp"
#include "app/point_text.hpp"
#include "core/compensation/three_cable_compensation.hpp"
#include "core/model/model_serialisation.hpp"
#include "studies/calibration/calibration_posterior.hpp"
#include "studies/compensation/compensated_errors.hpp"
#include "studies/output/json_output.hpp"
#include "studies/text_input.hpp"

namespace cdpr::app {

namespace {

struct CompensateFlags {
  ModelFlags model;
  std::string at;
  bool json = false;
  CorrectionTableFlags table;
  std::string from_calibration;
  int truths = 64;
  std::uint64_t seed = 1;
};

// The controller trusts the calibrated robot; the robot is one of `truths` draws of the
// calibration's uncertainty: the error compensation keeps.
int run_from_calibration(const CompensateFlags& flags, const core::EvaluationOptions& options, const core::Vec3& p_des,
                         std::ostream& out) {
  const studies::CalibrationPosterior posterior = studies::read_calibration(flags.from_calibration);
  const std::string model = nlohmann::json::parse(core::options_to_json(options)).dump();
  if (!posterior.model.empty() && posterior.model != model) {
    throw std::invalid_argument(fmt::format("--from-calibration {}: the fit was made with the model {}, this command asks for {}; "
                                            "pass the fit's model flags", flags.from_calibration, posterior.model, model));
  }
  core::require_inside_frame(posterior.calibrated, p_des);
  const std::vector<core::Robot> truths = studies::posterior_robots(posterior, options, flags.truths, flags.seed);
  const studies::CompensatedErrors e = studies::compensated_errors(posterior.calibrated, truths, {p_des}, options, {});
  if (flags.json) {
    const nlohmann::json doc = {{"p_des", studies::vec3_json(p_des)}, {"calibration", flags.from_calibration},
                                {"truths", truths.size()}, {"seed", flags.seed},
                                {"mean_error", studies::number_or_null(e.mean_error)}, {"max_error", e.max_error},
                                {"failures", e.failures}};
    out << doc.dump(2) << '\n';
    return 0;
  }
  fmt::print(out, "compensated with the calibrated model of {} at ({:g}, {:g}, {:g}), the robot drawn {} times from the "
                  "calibration's uncertainty (seed {}):\n  pose error mean {:.4f} mm, largest {:.4f} mm{}\n",
             flags.from_calibration, p_des.x(), p_des.y(), p_des.z(), truths.size(), flags.seed, 1e3 * e.mean_error,
             1e3 * e.max_error, e.failures ? fmt::format(" ({} draws without a feasible equilibrium)", e.failures) : "");
  return 0;
}

// The standard and the compensated command of the commanded set, and where each puts the platform.
struct CommandComparison {
  core::CompensatedSet command;
  core::SetResult standard;     ///< DEGM_E with the standard lengths
  core::SetResult compensated;  ///< DEGM_E with the compensated lengths
};

nlohmann::json compensated_cables_json(const core::CompensatedSet& c) {
  nlohmann::json cables = nlohmann::json::array();
  for (int k = 0; k < 3; ++k) {
    cables.push_back({{"cable", c.set[k] + 1},
                      {"standard", c.standard[k]},
                      {"compensated", c.compensated[k]},
                      {"correction", c.compensated[k] - c.standard[k]},
                      {"tension", c.tensions[k]}});
  }
  return cables;
}

void print_compensation_json(const core::Robot& robot, const core::EvaluationOptions& options, const core::CompensationResult& r,
                const CommandComparison* chosen, std::ostream& out) {
  nlohmann::json doc = {{"p_des", to_json(r.p_des)}, {"feasible", r.feasible()}};
  doc["set"] = chosen ? set_to_json(chosen->command.set) : nlohmann::json(nullptr);
  doc["cables"] = chosen ? compensated_cables_json(chosen->command) : nlohmann::json(nullptr);
  doc["standard"] = chosen ? to_json(chosen->standard) : nlohmann::json(nullptr);
  doc["compensated"] = chosen ? to_json(chosen->compensated) : nlohmann::json(nullptr);
  doc["candidates"] = nlohmann::json::array();
  for (std::size_t i = 0; i < r.commands.size(); ++i) {
    nlohmann::json c = to_json(r.reached[i]);
    c["holds"] = r.commands[i].holds(robot.cable.max_tension);
    c["cables"] = compensated_cables_json(r.commands[i]);
    doc["candidates"].push_back(c);
  }
  add_model_fields(robot, options, &doc);
  out << doc.dump(2) << '\n';
}

void print_compensation_text(const core::Robot& robot, const core::EvaluationOptions& options, const core::CompensationResult& r,
                const CommandComparison* chosen, std::ostream& out) {
  fmt::print(out, "{}\n", describe(robot, options));
  fmt::print(out, "p_des          {} m\n", format_point(r.p_des));
  if (!chosen) {
    fmt::print(out, "no candidate set holds the platform at p_des (every tension in [0, T_a], the equilibrium "
                    "feasible): nothing to command\n");
    return;
  }
  const core::CompensatedSet& c = chosen->command;
  fmt::print(out, "set            {} (of the sets that hold, the largest smallest tension)\n", core::set_label(c.set));
  fmt::print(out, "  {:<6}{:>14}{:>16}{:>15}{:>13}\n", "cable", "L_TS (m)", "L0 comp. (m)", "ΔL (mm)", "tension (N)");
  for (int k = 0; k < 3; ++k) {
    const bool zero = !(c.tensions[k] > core::CompensatedSet::kZeroTension);
    fmt::print(out, "  {:<6}{:>14.6f}{:>16.6f}{:>15.3f}{:>13.1f}{}\n", c.set[k] + 1, c.standard[k], c.compensated[k],
               (c.compensated[k] - c.standard[k]) * 1e3, c.tensions[k],
               zero ? "  at 0 N: commanded to its path, unstretched (--strict refuses it)" : "");
  }
  // Both commands on the same set: the standard one's error here can differ from `cdpr point`'s,
  // which picks the set of smallest error (MODEL.md §5).
  for (const auto& [label, reached] : {std::pair{"standard", &chosen->standard}, std::pair{"compensated", &chosen->compensated}}) {
    fmt::print(out, "{:<15}{} m, error {:.6f} mm, {} (set {})\n", label, format_point(reached->p), reached->error * 1e3,
               core::to_string(reached->status), core::set_label(c.set));
  }
  fmt::print(out, "candidates:\n");
  for (std::size_t i = 0; i < r.commands.size(); ++i) {
    const core::CompensatedSet& candidate = r.commands[i];
    fmt::print(out, "  {:<6}{:<7}tensions {:.1f}, {:.1f}, {:.1f} N, compensated solve {}\n", core::set_label(candidate.set),
               candidate.holds(robot.cable.max_tension) ? "holds" : "-", candidate.tensions[0], candidate.tensions[1],
               candidate.tensions[2], core::to_string(r.reached[i].status));
  }
}

int run_compensate(const CompensateFlags& flags, std::ostream& out) {
  const core::EquilibriumModel model = flags.model.equilibrium_model();  // its kind; combinations refused first
  const core::Robot& robot = model.robot();
  const core::EvaluationOptions& options = model.options();
  core::require_straight_compensation(options.model);  // before any work, for --grid too
  if (flags.table.spacing) {
    if (!flags.at.empty()) throw std::invalid_argument("cdpr compensate: give --at (one pose) or --grid (a table), not both");
    if (!flags.from_calibration.empty()) throw std::invalid_argument("cdpr compensate: --from-calibration takes --at, not --grid");
    return run_correction_table(robot, options, flags.table, out);
  }
  if (flags.at.empty()) throw std::invalid_argument("cdpr compensate: --at X,Y,Z (one pose) or --grid SPACING --box MIN:MAX (a table) is required");
  const core::Vec3 p_des = studies::parse_point(flags.at, "--at");
  if (!flags.from_calibration.empty()) return run_from_calibration(flags, options, p_des, out);
  if (model.kind() != core::EquilibriumKind::kThreeCables) {
    return run_every_cable_compensation(robot, options, p_des, flags.json, out);
  }
  const core::CompensationResult r = core::compensate_point(robot, p_des, options);
  std::unique_ptr<CommandComparison> chosen;
  if (r.chosen >= 0) {
    const auto i = static_cast<std::size_t>(r.chosen);
    chosen = std::make_unique<CommandComparison>(CommandComparison{
        r.commands[i], core::evaluate_set(robot, r.commands[i].set, p_des, p_des, options), r.reached[i]});
  }
  if (flags.json) {
    print_compensation_json(robot, options, r, chosen.get(), out);
  } else {
    print_compensation_text(robot, options, r, chosen.get(), out);
  }
  return 0;
}

}  // namespace

std::function<int(std::ostream& out)> add_compensate_command(CLI::App& app) {
  auto flags = std::make_shared<CompensateFlags>();
  CLI::App* cmd = app.add_subcommand("compensate", "compensated cable lengths at one desired pose: the standard and "
                                                   "the compensated command, the correction, the tensions, the pose each reaches");
  flags->model.add_to(*cmd);
  cmd->add_option("--at", flags->at, "desired pose X,Y,Z in m (negative values allowed)");
  cmd->add_flag("--json", flags->json, "machine-readable output (one JSON object)");
  cmd->add_option("--from-calibration", flags->from_calibration,
                  "a `cdpr calibrate fit` folder: the controller compensates with its calibrated robot, the robot is drawn "
                  "from its estimate and covariance (with --at)");
  cmd->add_option("--truths", flags->truths, "--from-calibration: robots drawn")->check(CLI::Range(1, 100000))->capture_default_str();
  cmd->add_option("--seed", flags->seed, "--from-calibration: seed of the draws")->capture_default_str();
  add_correction_table_flags(*cmd, &flags->table);
  return [flags, cmd](std::ostream& out) { return *cmd ? run_compensate(*flags, out) : -1; };
}

}  // namespace cdpr::app
