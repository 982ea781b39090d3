#pragma once
// The pretensioned controller (MODEL.md §11): at the desired pose it plans tensions t* with
// the standard model's structure matrix (straight cables from the fixed points A_i, no
// pulleys) by Pott's improved closed form between --min-tension and T_a (with its
// minimum-norm fallback, core/math/force_distribution.hpp), and commands the lengths that
// stretch to the standard ones under them, L0_i = L_TS,i / (1 + ε_i(t*_i)). With joint none
// the standard model is the true model, and the platform lands exactly at the desired pose.

#include <vector>

#include "core/math/force_distribution.hpp"
#include "core/model/model_options.hpp"
#include "core/robot/robot.hpp"

namespace cdpr::core {

struct PretensionedCommand {
  ForceDistribution planned;   ///< t*, N, in cable order
  std::vector<double> lengths; ///< commanded, m (the winches add each cable's length offset); empty unless planned
  bool holds() const { return planned.feasible() && !lengths.empty(); }
};

/// The standard model of `robot`: every pulley a fixed exit point (joint none, h = r_p = 0).
Robot standard_model(const Robot& robot);

/// The command at (p_des, R_des) (R_des ignored for a point mass); nothing planned where the
/// standard directions hold no tensions within [min_tension, T_a] (or P sits on a pulley).
/// @pre the robot is valid and p_des inside its frame.
PretensionedCommand pretensioned_command(const Robot& robot, const Vec3& p_des, const Mat3& R_des, const ModelOptions& model);

}  // namespace cdpr::core
