#include "app/rigid_point.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <fmt/ranges.h>

#include <cmath>

#include "app/model_flags.hpp"
#include "app/catenary_report.hpp"
#include "app/point_json.hpp"
#include "app/point_text.hpp"
#include "core/rigid/rigid_equilibrium.hpp"
#include "studies/output/json_output.hpp"

namespace cdpr::app {

namespace {

constexpr double kDegrees = 180.0 / M_PI;

nlohmann::json rows_json(const core::Mat3& R) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) rows.push_back(to_json(core::Vec3(R.row(i).transpose())));
  return rows;
}

std::vector<int> one_based(const std::vector<int>& cables) {
  std::vector<int> out;
  for (int i : cables) out.push_back(i + 1);
  return out;
}

}  // namespace

namespace {

double force_residual(const core::RigidResult& r) { return r.force_residual; }
double force_residual(const core::Equilibrium& e) { return e.residual; }

template <typename Result>
nlohmann::json rigid_json_of(const Result& r) {
  return {{"p_des", to_json(r.p_des)},
          {"R_des", rows_json(r.R_des)},
          {"rpy_des", to_json(core::rpy_from_rotation(r.R_des))},
          {"status", core::to_string(r.status)},
          {"feasible", r.feasible()},
          {"p", to_json(r.p)},
          {"R", rows_json(r.R)},
          {"rpy", to_json(core::rpy_from_rotation(r.R))},
          {"error", studies::number_or_null(r.error)},
          {"orientation_error", studies::number_or_null(r.orientation_error)},
          {"tensions", r.tensions},
          {"slack", one_based(r.slack)},
          {"min_stiffness_eigenvalue", studies::number_or_null(r.min_stiffness_eigenvalue)},
          {"force_residual", studies::number_or_null(force_residual(r))},
          {"moment_residual", studies::number_or_null(r.moment_residual)},
          {"iterations", r.iterations}};
}

}  // namespace

nlohmann::json rigid_json(const core::RigidResult& r) { return rigid_json_of(r); }
nlohmann::json rigid_json(const core::Equilibrium& e) { return rigid_json_of(e); }

std::string format_angles(const core::Vec3& rpy) {
  return fmt::format("roll {:.4f}, pitch {:.4f}, yaw {:.4f} deg", rpy.x() * kDegrees, rpy.y() * kDegrees,
                     rpy.z() * kDegrees);
}

namespace {

void print_rigid(const core::Equilibrium& r, std::ostream& out) {
  fmt::print(out, "p_des            {} m, {}\n", format_point(r.p_des), format_angles(core::rpy_from_rotation(r.R_des)));
  fmt::print(out, "status           {}\n", core::to_string(r.status));
  fmt::print(out, "solved p         {} m\n", format_point(r.p));
  fmt::print(out, "solved R         {}\n", format_angles(core::rpy_from_rotation(r.R)));
  for (int i = 0; i < 3; ++i) fmt::print(out, "                 [{:+.9f} {:+.9f} {:+.9f}]\n", r.R(i, 0), r.R(i, 1), r.R(i, 2));
  fmt::print(out, "position error   {:.3f} mm\n", r.error * 1e3);
  fmt::print(out, "orientation err  {:.3f} mrad ({:.4f} deg)\n", r.orientation_error * 1e3, r.orientation_error * kDegrees);
  std::string tensions;
  for (double t : r.tensions) tensions += fmt::format("{}{:.1f}", tensions.empty() ? "" : ", ", t);
  fmt::print(out, "tensions         {} N\n", tensions);
  fmt::print(out, "slack cables     {}\n", r.slack.empty() ? "none" : fmt::format("{}", fmt::join(one_based(r.slack), ", ")));
  fmt::print(out, "min stiffness    {:.4g} (smallest eigenvalue; > 0: stable)\n", r.min_stiffness_eigenvalue);
  fmt::print(out, "residual         {:.1e} N, {:.1e} N m after {} iterations\n", r.residual, r.moment_residual,
             r.iterations);
}

}  // namespace

int print_rigid_point(const core::EquilibriumModel& model, const core::Equilibrium& r, bool json, std::ostream& out) {
  const core::Robot& robot = model.robot();
  const core::EvaluationOptions& options = model.options();
  std::vector<int> cables;
  std::vector<core::Vec3> attachments;
  for (int i = 0; i < robot.cable_count(); ++i) {
    cables.push_back(i);
    attachments.push_back(core::attachment(robot, i, r.p, r.R));
  }
  const bool catenary = options.model.cable_shape == core::CableShape::kCatenary;
  std::vector<CatenaryReport> pulls;
  if (catenary && r.status != core::SetStatus::kInaccessible) {
    std::vector<double> L0 = r.commanded;
    for (int i = 0; i < robot.cable_count(); ++i) L0[static_cast<std::size_t>(i)] += robot.length_offset(i);
    pulls = catenaries_at(robot, cables, L0, attachments, options.model.exact_dr && core::has_exact_equilibrium(robot));
  }
  if (json) {
    nlohmann::json doc = rigid_json(r);
    if (catenary) doc["catenaries"] = catenaries_json(pulls);
    add_model_fields(robot, options, &doc);
    out << doc.dump(2) << '\n';
    return 0;
  }
  fmt::print(out, "{}\n", describe(robot, options));
  print_rigid(r, out);
  if (catenary) print_catenaries(pulls, out);
  return 0;
}

}  // namespace cdpr::app
