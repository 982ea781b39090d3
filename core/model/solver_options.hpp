#pragma once
// How the three-cable model's DEGM_E is solved (MODEL.md §5): the solver and its tolerances.

#include <string>

#include "core/support/enum_names.hpp"

namespace cdpr::core {

enum class SolverKind {
  kNewton,  ///< the three equations at once, ceres::TinySolver with an analytic Jacobian
  kPaper,   ///< the paper's nested successive iterations (§2.2.3, Fig. 6), reference
};

inline constexpr auto kSolverNames = enum_names(std::pair{SolverKind::kNewton, "newton"}, std::pair{SolverKind::kPaper, "paper"});
static_assert(kSolverNames.complete(), "name every SolverKind in kSolverNames");

inline std::string to_string(SolverKind kind) { return kSolverNames.name(kind); }
/// "newton" or "paper". @throws std::invalid_argument otherwise.
inline SolverKind parse_solver(const std::string& text) { return parse_enum(kSolverNames, text, "solver"); }

struct SolverOptions {
  SolverKind kind = SolverKind::kNewton;
  /// A Newton solve has converged when max_i |residual_i| <= this, m (checked on the result,
  /// whatever TinySolver says). The paper's scheme converges when its stop criterion is met
  /// and max_i |residual_i| <= epsilon_p.
  double residual_tolerance = 1e-9;
  int max_iterations = 50;       ///< Newton iterations
  double epsilon_p = 1e-5;       ///< paper scheme's stop criterion |dp| < eps_P, m (Table 1)
  int max_paper_iterations = 2000;  ///< total geometric steps of the paper scheme
};

}  // namespace cdpr::core
