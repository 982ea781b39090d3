#pragma once
// The platform's force balance with sagging cables (docs/sag.md): each cable an elastic
// catenary from its sheave (core/sag/sagging_cable.hpp) pulling the platform along its end tangent,
//   r(p) = -sum_i f_i(p) - w_ext,  f_i the catenary's force on the platform,
// the straight model's sum_i t_i u_Ei - w_ext when the cables are weightless. Its Jacobian is
// each catenary's by the implicit function theorem.

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/robot/robot.hpp"
#include "core/math/rotation.hpp"
#include "core/model/model_options.hpp"
#include "core/sag/sagging_cable.hpp"

namespace cdpr::core {

/// Everything constant while solving one pose, and each cable's last solve (a warm start).
struct CatenaryBalance {
  const Robot* robot = nullptr;
  std::vector<int> cables;         ///< the cables holding the platform (0-based): every one, or a set
  std::vector<double> L0;          ///< the unstretched length of each of `cables`, m
  double weight_per_length = 0.0;  ///< w = linear mass x g, N/m
  Vec3 w_ext = Vec3::Zero();       ///< the platform's weight, (0, 0, -M g), N
  bool exact_dr = false;           ///< DR lever arms on the exact universal joint's bisector
  /// Each cable's last converged catenary (none yet: not converged). A warm start changes
  /// where Newton starts, not what it converges to (1e-12 of the length).
  mutable std::vector<SaggingCable> warm;
};

/// Refuses a robot whose cable law is not linear: the elastic catenary (core/cable/elastic_catenary.hpp)
/// is the linear law's. @throws std::invalid_argument naming the law.
void require_linear_law_for_catenary(const Robot& robot);

/// `cables` with their unstretched lengths (m, same order); `exact_dr` as the straight model's.
/// @throws std::invalid_argument for a negative or non-finite linear mass, or as
///         require_linear_law_for_catenary.
CatenaryBalance make_catenary_balance(const Robot& robot, std::vector<int> cables, std::vector<double> L0, bool exact_dr);

/// One cable's pull on the platform at its attachment point.
struct CatenaryPull {
  bool valid = false;  ///< false where no catenary reaches and the cable is not slack
  bool slack = false;  ///< no longer than its straight path: it pulls with nothing (weightless)
  SaggingCable cable;  ///< the catenary (when valid and not slack)
};

/// Cable k of the balance (an index into balance.cables) attached at P. A weightless cable
/// whose straight path is no longer than its unstretched length is slack, as in the straight
/// model; a heavy one hangs as a catenary, and is slack only where its catenary fails there.
CatenaryPull catenary_pull(const CatenaryBalance& balance, int k, const Vec3& P);

/// The residual r(p) above at a point mass (every cable attached at p) and its Jacobian
/// dr/dp; `pulls` receives each cable's. False where a cable is invalid.
bool catenary_force_balance(const CatenaryBalance& balance, const Vec3& p, Vec3* residual, Mat3* jacobian,
                            std::vector<CatenaryPull>* pulls = nullptr);

/// The cable's largest tension, N (0 when slack): the tension grows with height along the
/// catenary, so it is T_D at the sheave, or the platform's end where that is higher than D.
inline double largest_tension(const CatenaryPull& pull) {
  if (pull.slack) return 0.0;
  return std::max(pull.cable.tension_at_sheave, std::hypot(pull.cable.forces.horizontal, pull.cable.forces.vertical_end));
}

/// The point mass's balance solved by Levenberg-Marquardt (Ceres TinySolver) with its
/// implicit Jacobian.
struct CatenarySolve {
  bool valid = false;  ///< every cable's catenary reached p (or the cable is slack there)
  Vec3 p = Vec3::Zero();
  double residual = std::numeric_limits<double>::infinity();  ///< ||r(p)||, N
  int iterations = 0;
  std::vector<CatenaryPull> pulls;  ///< each cable's at p
};

/// The balance solved from `start`.
CatenarySolve solve_catenary_balance(const CatenaryBalance& balance, const Vec3& start, int max_iterations);

/// Refuses options the catenary model does not have: rigid cables (an inextensible catenary
/// has no finite E S here) and --tension-at desired.
void require_catenary_options(const ModelOptions& model);

}  // namespace cdpr::core
