#pragma once
// Solvers of DEGM_E for one three-cable set.

#include <string>

#include "core/degm_problem.hpp"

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

struct DegmSolution {
  bool converged = false;
  int iterations = 0;     ///< Newton iterations, or geometric steps of the paper scheme
  double residual = 0.0;  ///< max_i |L_TE,i - L0_i (1 + t_i / (E S))| at p, m (inf if invalid)
  Vec3 p = Vec3::Zero();
  DegmState<double> state;  ///< geometry, tensions and residual at p (state.valid false if none)
};

/// Solves DEGM_E from `start` (p_des: the low branch near it) with the selected solver.
DegmSolution solve_degm(const DegmProblem& problem, const Vec3& start,
                        const SolverOptions& options);

DegmSolution solve_degm_newton(const DegmProblem& problem, const Vec3& start,
                               const SolverOptions& options);
DegmSolution solve_degm_paper(const DegmProblem& problem, const Vec3& start,
                              const SolverOptions& options);

}  // namespace cdpr::core
