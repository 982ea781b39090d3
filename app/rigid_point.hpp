#pragma once
// `cdpr point` on a rigid platform (MODEL.md §9): the six-equation equilibrium at one desired
// pose, as text or JSON.

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "core/equilibrium/equilibrium_model.hpp"
#include "core/three_cable/point_evaluation.hpp"
#include "core/rigid/rigid_equilibrium.hpp"

namespace cdpr::app {

/// The `cdpr point --json` object of a rigid platform's equilibrium (p, R, rpy, errors,
/// tensions, slack cables, stiffness, residuals, status).
nlohmann::json rigid_json(const core::RigidResult& r);
nlohmann::json rigid_json(const core::Equilibrium& e);

/// "roll R, pitch P, yaw Y deg" of rpy in rad.
std::string format_angles(const core::Vec3& rpy);

/// Prints a rigid platform's equilibrium `e` of `model` (its desired orientation the
/// options'). Returns the exit code (0).
int print_rigid_point(const core::EquilibriumModel& model, const core::Equilibrium& e, bool json, std::ostream& out);

}  // namespace cdpr::app
