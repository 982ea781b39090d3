#pragma once
// Each cable's catenary where the platform rests, for `cdpr point` under --cable-model
// catenary: its forces at both ends, its largest tension and its sag.

#include <nlohmann/json.hpp>
#include <ostream>
#include <vector>

#include "core/sag/catenary_balance.hpp"

namespace cdpr::app {

/// One cable's catenary and its sag (m, the largest distance from its chord).
struct CatenaryReport {
  int cable = 0;  ///< 0-based
  core::CatenaryPull pull;
  double sag = 0.0;
};

/// The cables `cables` (0-based) with unstretched lengths L0 (m), attached at `attachments`
/// (m, same order), solved afresh; `exact_dr` as the model's.
std::vector<CatenaryReport> catenaries_at(const core::Robot& robot, const std::vector<int>& cables,
                                          const std::vector<double>& L0, const std::vector<core::Vec3>& attachments,
                                          bool exact_dr);

/// One object per cable: "cable" (1-based), "slack", "tension_at_sheave" (N), "platform_end"
/// and "sheave_end" with "horizontal" (N, the tension's horizontal component) and "vertical"
/// (N, the vertical component of the cable's pull on that end, upwards positive),
/// "force_on_platform" (N), "tangent_point" (m), "sag" (m, the largest distance from the
/// chord) and "useful_unstretched_length" (m).
nlohmann::json catenaries_json(const std::vector<CatenaryReport>& cables);

/// The same as a table.
void print_catenaries(const std::vector<CatenaryReport>& cables, std::ostream& out);

}  // namespace cdpr::app
