#include "core/three_cable/degm_problem.hpp"

#include <Eigen/LU>
#include <stdexcept>

#include "core/cable/cable_derivatives.hpp"

namespace cdpr::core {

DegmProblem make_degm_problem_with_lengths(const Robot& robot, const CableSet& set, const Vec3& commanded,
                                           const ModelOptions& options) {
  DegmProblem problem;
  problem.set = set;
  problem.w_ext = robot.external_force();
  for (int k = 0; k < 3; ++k) {
    problem.pulleys[k] = robot.pulley_of(set[k]);
    problem.exact_dr = problem.exact_dr || (options.exact_dr && has_exact_equilibrium(problem.pulleys[k].joint));
    problem.mounts[k] = robot.mount(set[k]);
    problem.unstretched_length[k] = commanded[k] + robot.length_offset(set[k]);
    problem.laws[k] = robot.cable_law(set[k], options.elastic);
  }
  return problem;
}

DegmProblem make_degm_problem(const Robot& robot, const CableSet& set, const Vec3& p_des,
                              const ModelOptions& options) {
  Vec3 standard;
  for (int k = 0; k < 3; ++k) {
    standard[k] = standard_length<double>(robot.pulleys[set[k]], robot.winches[set[k]], p_des);
  }
  return make_degm_problem_with_lengths(robot, set, standard, options);
}

Eigen::Matrix3d degm_jacobian(const DegmProblem& problem, const Vec3& p,
                              const DegmState<double>& state) {
  std::array<CableDerivatives, 3> d;
  Eigen::Matrix3d sum_t_du = Eigen::Matrix3d::Zero();  // sum_i t_i du_Ei/dp
  Eigen::Matrix3d U;
  for (int k = 0; k < 3; ++k) {
    d[k] = cable_derivatives(problem.mounts[k], problem.pulleys[k], p, state.cables[k]);
    sum_t_du += state.tensions[k] * d[k].du_E_dp;
    U.col(k) = state.cables[k].u_E;
  }
  // U t = w  =>  U dt + (sum_i t_i du_i) = 0.
  const Eigen::Matrix3d dt_dp = -U.partialPivLu().solve(sum_t_du);
  Eigen::Matrix3d J;
  for (int k = 0; k < 3; ++k) {
    J.row(k) = d[k].grad_L_TE -
               problem.unstretched_length[k] * problem.laws[k].strain_slope(state.tensions[k]) * dt_dp.row(k);
  }
  return J;
}

}  // namespace cdpr::core
