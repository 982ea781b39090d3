#pragma once
// A study context for the studies' tests: a preset robot, writing into a test's own folder.

#include <string>

#include "studies/study_context.hpp"

namespace cdpr::test {

inline studies::StudyContext study_context(const std::string& preset, core::Joint joint, const std::string& out) {
  studies::StudyContext ctx;
  ctx.robot = core::preset_robot(preset);
  ctx.robot.pulley = {joint, 0.1, 0.0665};
  ctx.out_dir = out;
  return ctx;
}

}  // namespace cdpr::test
