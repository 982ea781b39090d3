#pragma once
// DEGM_E for one three-cable set (MODEL.md §5): find p with
//   L_TE,i(p) = L0_i (1 + ε_i(t_i(p))),   i in the active set,
// ε_i the cable law's strain at a tension (t / (E S) for the linear law, MODEL.md §10),
// where L0_i = L_TS,i(p_des) are the lengths the standard model commands.

#include <array>
#include <string>

#include "core/cable/cable_geometry.hpp"
#include "core/cable/cable_law.hpp"
#include "core/model/model_options.hpp"
#include "core/robot/robot.hpp"
#include "core/three_cable/statics.hpp"

namespace cdpr::core {

/// Indices (0-based) of the three active cables.
using CableSet = std::array<int, 3>;

/// Everything constant while solving one (p_des, set) pair.
struct DegmProblem {
  CableSet set{};
  std::array<CableMount, 3> mounts;  ///< each cable's A, C and swivel axis
  std::array<PulleyDesign, 3> pulleys;  ///< each cable's of the set
  bool exact_dr = false;  ///< the exact-DR option, where some cable of the set has a DR pulley
  Vec3 w_ext = Vec3::Zero();
  Vec3 unstretched_length = Vec3::Zero();  ///< L0 of the set's cables, m
  std::array<CableLaw, 3> laws;  ///< each cable's of the set; inextensible for rigid cables
  /// Rigid cables (the DGM_E alone): no tension stretches them.
  bool inextensible() const { return laws[0].compliance() == 0.0; }
};

/// Builds the problem of `set` for the standard lengths commanded at p_des.
DegmProblem make_degm_problem(const Robot& robot, const CableSet& set, const Vec3& p_des,
                              const ModelOptions& options);

/// Builds the problem of `set` for given commanded lengths of its cables (m, in set order; the
/// unstretched length is the command plus the cable's length offset): a controller that
/// commands other lengths than the standard ones (core/compensation/three_cable_compensation.hpp).
DegmProblem make_degm_problem_with_lengths(const Robot& robot, const CableSet& set, const Vec3& commanded,
                                           const ModelOptions& options);

/// Per-cable geometry, tensions and residual of DEGM_E at a pose.
template <typename T>
struct DegmState {
  std::array<CableGeometry<T>, 3> cables;
  Vec3T<T> tensions;
  Vec3T<T> residual;  ///< L_TE - L0 (1 + ε(t)), m (ε(t) = t / (E S) for the linear law)
  bool valid = false;  ///< every tangent construction valid and the directions span space
};

/// Evaluates DEGM_E at p (double or ceres::Jet).
template <typename T>
DegmState<T> evaluate_degm(const DegmProblem& problem, const Vec3T<T>& p) {
  DegmState<T> state;
  for (int k = 0; k < 3; ++k) {
    state.cables[k] = cable_geometry<T, GeometryOutputs::kLengths>(
        problem.mounts[k], problem.pulleys[k], p, problem.exact_dr);
    if (!state.cables[k].valid()) return state;
  }
  if (!solve_tensions<T>(state.cables[0].u_E, state.cables[1].u_E, state.cables[2].u_E,
                         problem.w_ext.cast<T>(), &state.tensions)) {
    return state;
  }
  for (int k = 0; k < 3; ++k) {
    state.residual[k] = state.cables[k].L_TE -
                        problem.unstretched_length[k] * (T(1.0) + problem.laws[k].strain(state.tensions[k]));
    if (!(value_of(state.residual[k]) == value_of(state.residual[k]))) return state;  // beyond a law's largest tension
  }
  state.valid = true;
  return state;
}

/// Autodiff functor for ceres::TinySolverAutoDiffFunction (and the Jet tests).
struct DegmResidualFunctor {
  enum { NUM_RESIDUALS = 3, NUM_PARAMETERS = 3 };
  const DegmProblem* problem;
  template <typename T>
  bool operator()(const T* x, T* residual) const {
    const DegmState<T> state = evaluate_degm<T>(*problem, Vec3T<T>(x[0], x[1], x[2]));
    for (int k = 0; k < 3; ++k) residual[k] = state.valid ? state.residual[k] : T(kInvalidResidual);
    return state.valid;
  }
  /// Residual reported where the geometry breaks, so that a solver step there is rejected.
  static constexpr double kInvalidResidual = 1e3;
};

/// Analytic Jacobian d residual / d p at a valid state (not for the exact-DR option).
Eigen::Matrix3d degm_jacobian(const DegmProblem& problem, const Vec3& p,
                              const DegmState<double>& state);

}  // namespace cdpr::core
