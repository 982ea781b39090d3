#pragma once
// Analytic derivatives of one cable's IGM_E with respect to the platform position.
//
// Two facts keep them short. (1) The free segment leaves the sheave tangentially, so the
// motion of D along the sheave is along u_E and does not turn u_E: in the pulley plane
// du_E = (I - u u^T)(dP - dH)/l_E. (2) Moving P out of the plane turns the whole plane
// about the swivel axis: du_E = (u_s / s_P) n n^T dP, n the plane normal. The length grows
// with the ends: dL_TE = u_E.dP - (u_E + u_KC).dH, u_KC the unit vector from K to C.

#include <Eigen/Core>

#include "core/cable/cable_geometry.hpp"

namespace cdpr::core {

struct CableDerivatives {
  Eigen::RowVector3d grad_L_TE;  ///< d L_TE / d p
  Eigen::Matrix3d du_E_dp;       ///< d u_E / d p
};

/// Derivatives at the pose where `geometry` was built (valid geometry only).
/// @pre the exact-DR option is off: its lever arm solves a fixed point (use Jets there).
CableDerivatives cable_derivatives(const Vec3& A, const Vec3& C, const PulleyDesign& pulley,
                                   const Vec3& p, const CableGeometry<double>& geometry);

/// The same on a mount (MODEL.md §11): in the pulley's frame, turned back.
CableDerivatives cable_derivatives(const CableMount& mount, const PulleyDesign& pulley, const Vec3& p,
                                   const CableGeometry<double>& geometry);

}  // namespace cdpr::core
