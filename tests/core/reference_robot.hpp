#pragma once
// A core robot in the independent rigid-platform reference's terms (rigid_reference.hpp):
// SR pulleys and none only, which is all the reference models.

#include "core/cable/pulley.hpp"
#include "core/robot/robot.hpp"
#include "tests/core/rigid_reference.hpp"

namespace cdpr::test {

inline rigid_reference::Robot as_reference_robot(const core::Robot& robot) {
  namespace rr = rigid_reference;
  rr::Robot out;
  for (int i = 0; i < robot.cable_count(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const core::PulleyDesign& pulley = robot.pulley_of(i);
    out.cables.push_back({robot.pulleys[k], robot.winches[k], robot.anchor(i),
                          pulley.joint == core::Joint::kNone ? rr::Joint::none : rr::Joint::sr,
                          core::effective_lever_arm(pulley), core::effective_radius(pulley), robot.young_modulus(i)});
  }
  out.d_c = robot.cable.diameter;
  out.M = robot.platform_mass;
  out.g = robot.gravity;
  out.c = robot.center_of_mass;
  return out;
}

}  // namespace cdpr::test
