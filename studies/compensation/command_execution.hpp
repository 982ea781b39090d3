#pragma once
// A controller's command executed by a robot: the unstretched lengths it pays out, and the
// equilibrium the robot's model reaches with them. The robot that executes may differ from
// the one the command was computed for (the truth of a compensated response), which is the
// point of the compensated responses of plans.

#include <vector>

#include "core/three_cable/point_evaluation.hpp"

namespace cdpr::studies {

/// Commanded lengths of every cable, m (the unstretched length is the command plus the cable's
/// length offset); with `set` (the three-cable model) only the set's cables are paid out (the
/// others NaN).
struct LengthCommand {
  std::vector<double> lengths;
  bool three_cables = false;
  core::CableSet set{};
  std::vector<double> tensions;  ///< a compensated command's planned tensions, N (NaN outside the set)
};

struct ExecutedCommand {
  core::SetStatus status = core::SetStatus::kInaccessible;
  core::Vec3 p = core::Vec3::Zero();     ///< the equilibrium, m
  core::Mat3 R = core::Mat3::Identity();  ///< its orientation (rigid platforms)
  double error = 0.0;              ///< ||p - p_des||, m
  double orientation_error = 0.0;  ///< rad (rigid platforms)
  std::vector<double> tensions;    ///< N, cable order (every cable; the set's for three cables, others NaN)
  bool feasible() const { return status == core::SetStatus::kConverged; }
};

/// The equilibrium `robot` reaches at p_des with `command`: DEGM_E of the set (MODEL.md §5)
/// or the every-cable model (§8, §9 at options.model.orientation).
ExecutedCommand execute_command(const core::Robot& robot, const core::Vec3& p_des, const LengthCommand& command,
                                const core::EvaluationOptions& options);

/// The compensated command at p_des computed with `model` (core/compensation/three_cable_compensation.hpp for the
/// three-cable model, core/compensation/every_cable_compensation.hpp for every cable); false when nothing
/// can be commanded there.
bool compensated_command(const core::Robot& model, const core::Vec3& p_des, const core::EvaluationOptions& options,
                         LengthCommand* out);

/// The standard lengths of every cable at p_des (at options.model.orientation for a rigid
/// platform), m.
std::vector<double> standard_lengths(const core::Robot& robot, const core::Vec3& p_des,
                                     const core::EvaluationOptions& options);

}  // namespace cdpr::studies
