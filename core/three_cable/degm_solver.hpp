#pragma once
// Solvers of DEGM_E for one three-cable set.

#include <string>

#include "core/model/solver_options.hpp"
#include "core/three_cable/degm_problem.hpp"

namespace cdpr::core {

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
