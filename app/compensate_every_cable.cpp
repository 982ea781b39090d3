#include "app/compensate_every_cable.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "app/model_flags.hpp"
#include "app/point_json.hpp"
#include "app/point_text.hpp"
#include "app/rigid_point.hpp"
#include "core/compensation/three_cable_compensation.hpp"
#include "core/compensation/every_cable_compensation.hpp"

namespace cdpr::app {

namespace {

nlohmann::json every_cable_compensation_json(const core::EveryCableCommand& c) {
  nlohmann::json cables = nlohmann::json::array();
  for (std::size_t k = 0; k < c.compensated.size(); ++k) {
    cables.push_back({{"cable", k + 1},
                      {"standard", c.standard[k]},
                      {"compensated", c.compensated[k]},
                      {"correction", c.compensated[k] - c.standard[k]},
                      {"tension", c.distribution.tensions[static_cast<Eigen::Index>(k)]}});
  }
  return cables;
}

void print_every_cable_compensation_json(const core::Robot& robot, const core::EvaluationOptions& options,
                          const core::EveryCableCompensation& r, std::ostream& out) {
  const core::EveryCableCommand& c = r.command;
  nlohmann::json doc = {{"p_des", to_json(r.standard.p_des)}, {"feasible", r.feasible()}};
  if (robot.rigid_platform()) doc["rpy_des"] = to_json(options.model.orientation);
  doc["distribution"] = {{"rule", "pott-improved-closed-form"},
                         {"method", c.valid ? core::to_string(c.distribution.method) : "inaccessible"},
                         {"lower", c.lower},
                         {"upper", c.upper},
                         {"residual", c.valid ? nlohmann::json(c.distribution.residual) : nlohmann::json(nullptr)}};
  doc["cables"] = c.holds() ? every_cable_compensation_json(c) : nlohmann::json(nullptr);
  doc["standard"] = rigid_json(r.standard);
  doc["compensated"] = c.holds() ? rigid_json(r.compensated) : nlohmann::json(nullptr);
  add_model_fields(robot, options, &doc);
  out << doc.dump(2) << '\n';
}

void print_reached(const char* label, const core::Robot& robot, const core::RigidResult& reached, std::ostream& out) {
  const std::string orientation =
      robot.rigid_platform() ? fmt::format(", orientation error {:.6f} mrad", reached.orientation_error * 1e3) : "";
  fmt::print(out, "{:<15}{} m, error {:.6f} mm{}, {}\n", label, format_point(reached.p), reached.error * 1e3, orientation,
             core::to_string(reached.status));
}

void print_every_cable_compensation_text(const core::Robot& robot, const core::EvaluationOptions& options,
                          const core::EveryCableCompensation& r, std::ostream& out) {
  const core::EveryCableCommand& c = r.command;
  fmt::print(out, "{}\n", describe(robot, options));
  fmt::print(out, "p_des          {} m{}\n", format_point(r.standard.p_des),
             robot.rigid_platform() ? ", " + format_angles(options.model.orientation) : "");
  if (!c.holds()) {
    fmt::print(out, "no tension distribution in [{:g}, {:g}] N holds the platform at p_des{}: nothing to command\n",
               c.lower, c.upper, c.valid ? "" : " (a cable's geometry breaks there)");
    print_reached("standard", robot, r.standard, out);
    return;
  }
  fmt::print(out, "tensions       Pott's improved closed form in [{:g}, {:g}] N ({}), residual {:.1e} N\n", c.lower,
             c.upper, c.distribution.method == core::DistributionMethod::kClosedForm ? "closed form" : "minimum-norm fallback",
             c.distribution.residual);
  fmt::print(out, "  {:<6}{:>14}{:>16}{:>15}{:>13}\n", "cable", "L_TS (m)", "L0 comp. (m)", "ΔL (mm)", "tension (N)");
  for (std::size_t k = 0; k < c.compensated.size(); ++k) {
    const double t = c.distribution.tensions[static_cast<Eigen::Index>(k)];
    fmt::print(out, "  {:<6}{:>14.6f}{:>16.6f}{:>15.3f}{:>13.1f}{}\n", k + 1, c.standard[k], c.compensated[k],
               (c.compensated[k] - c.standard[k]) * 1e3, t,
               t > core::CompensatedSet::kZeroTension ? "" : "  at 0 N: commanded to its path, unstretched");
  }
  print_reached("standard", robot, r.standard, out);
  print_reached("compensated", robot, r.compensated, out);
}

}  // namespace

int run_every_cable_compensation(const core::Robot& robot, const core::EvaluationOptions& options, const core::Vec3& p_des,
                               bool json, std::ostream& out) {
  const core::EveryCableCompensation r =
      core::compensate_every_cable_point(robot, p_des, core::rotation_from_rpy(options.model.orientation), options);
  if (json) {
    print_every_cable_compensation_json(robot, options, r, out);
  } else {
    print_every_cable_compensation_text(robot, options, r, out);
  }
  return 0;
}

}  // namespace cdpr::app
