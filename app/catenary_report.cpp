#include "app/catenary_report.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "app/point_json.hpp"

namespace cdpr::app {

std::vector<CatenaryReport> catenaries_at(const core::Robot& robot, const std::vector<int>& cables,
                                          const std::vector<double>& L0, const std::vector<core::Vec3>& attachments,
                                          bool exact_dr) {
  const core::CatenaryBalance balance = core::make_catenary_balance(robot, cables, L0, exact_dr);
  std::vector<CatenaryReport> out;
  for (std::size_t k = 0; k < cables.size(); ++k) {
    CatenaryReport r{cables[k], core::catenary_pull(balance, static_cast<int>(k), attachments[k]), 0.0};
    r.sag = core::catenary_sag(r.pull.cable, attachments[k], robot.axial_stiffness(cables[k]), balance.weight_per_length);
    out.push_back(std::move(r));
  }
  return out;
}

namespace {

nlohmann::json end_json(double horizontal, double vertical) { return {{"horizontal", horizontal}, {"vertical", vertical}}; }

nlohmann::json pull_json(const CatenaryReport& r) {
  const core::CatenaryPull& pull = r.pull;
  nlohmann::json out = {{"cable", r.cable + 1}, {"slack", pull.slack}, {"valid", pull.valid}};
  if (!pull.valid || pull.slack) return out;
  const core::SaggingCable& c = pull.cable;
  out["tension_at_sheave"] = c.tension_at_sheave;
  out["platform_end"] = end_json(c.forces.horizontal, c.force_on_platform.z());
  out["sheave_end"] = end_json(c.forces.horizontal, c.force_on_sheave.z());
  out["force_on_platform"] = to_json(c.force_on_platform);
  out["tangent_point"] = to_json(c.D);
  out["sag"] = r.sag;
  out["useful_unstretched_length"] = c.useful_unstretched;
  return out;
}

}  // namespace

nlohmann::json catenaries_json(const std::vector<CatenaryReport>& cables) {
  nlohmann::json out = nlohmann::json::array();
  for (const CatenaryReport& r : cables) out.push_back(pull_json(r));
  return out;
}

void print_catenaries(const std::vector<CatenaryReport>& cables, std::ostream& out) {
  fmt::print(out, "catenaries:\n  {:<6}{:>12}{:>14}{:>14}{:>12}{:>10}\n", "cable", "H (N)", "V platform N", "V sheave N",
             "T_D (N)", "sag mm");
  for (const CatenaryReport& r : cables) {
    if (!r.pull.valid || r.pull.slack) {
      fmt::print(out, "  {:<6}{}\n", r.cable + 1, r.pull.valid ? "slack" : "no catenary");
      continue;
    }
    const core::SaggingCable& c = r.pull.cable;
    fmt::print(out, "  {:<6}{:>12.2f}{:>14.2f}{:>14.2f}{:>12.2f}{:>10.3f}\n", r.cable + 1, c.forces.horizontal,
               c.force_on_platform.z(), c.force_on_sheave.z(), c.tension_at_sheave, r.sag * 1e3);
  }
}

}  // namespace cdpr::app
