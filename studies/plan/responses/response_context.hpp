#pragma once
// What a response kind's validate and measure see (response_kind.hpp): the robot before
// any run, or one run with its RW_max and RW_C; and where its values go.

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/workspace/workspace.hpp"
#include "studies/study_context.hpp"
#include "studies/workspace/workspace_study.hpp"

namespace cdpr::studies {

/// What the responses of every run share: RW_C, when one needs it.
struct PlanDomain {
  std::optional<core::AxisBox> rw_c;
};

/// The variables of an expression: the numeric factors, then the values of the responses
/// listed before it (named by expression_variable), and at a run their values.
struct ExpressionScope {
  std::vector<std::string> names;
  std::vector<double> values;  ///< empty while the plan is validated
};

/// What a response's validate sees: the plan's robot, before any run.
struct ResponseCheck {
  const StudyContext& ctx;       ///< the robot with the [fixed] parameters, the memory budget
  const std::string& source;     ///< the plan file, for messages
  std::string what;              ///< "response \"NAME\"", for messages
  const ExpressionScope& scope;  ///< the names only
};

/// What a response's measure sees: one run.
struct ResponseRun {
  const StudyContext& ctx;      ///< the run's robot and options
  const PlanDomain& domain;
  const Workspace& workspace;   ///< the run's RW_max search, when some response needs it
  std::string stage;            ///< names the response's stages and point sets: "run_3_index"
  const ExpressionScope& scope;
};

/// The values of a run's responses, in the order of the responses and their value names.
struct ResponseValues {
  std::vector<double> values;     ///< NaN where a response has no feasible point
  std::vector<double> errors;     ///< each value's estimated error (global indices), else NaN
  std::size_t index_solves = 0;   ///< desired poses the global indices evaluated
};

/// Runs `check`; its std::invalid_argument is rethrown as "WHAT: message".
template <typename Check>
void check_as(const std::string& what, Check&& check) {
  try {
    check();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(what + ": " + e.what());
  }
}

}  // namespace cdpr::studies
