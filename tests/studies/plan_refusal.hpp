#pragma once
// What a plan text's validation says, for the tests of plan files: the message of the first
// refusal, or "no error".
#include <stdexcept>
#include <string>

#include "studies/plan/plan_file.hpp"
#include "studies/plan/plan_run.hpp"

namespace cdpr::test {

/// A context on CDPR4 that writes nothing.
inline studies::StudyContext plan_context() {
  studies::StudyContext ctx;
  ctx.robot = core::preset_robot("cdpr4");
  return ctx;
}

inline std::string plan_refusal(const std::string& text) {
  try {
    studies::validate_plan(plan_context(), studies::parse_plan(text, "bad.toml"));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace cdpr::test
