#include "core/cable/cable_derivatives.hpp"

#include <cassert>

namespace cdpr::core {

CableDerivatives cable_derivatives(const Vec3& A, const Vec3& C, const PulleyDesign& pulley,
                                   const Vec3& p, const CableGeometry<double>& geometry) {
  assert(geometry.valid());
  using Mat2 = Eigen::Matrix2d;
  using Vec2 = Eigen::Vector2d;
  const Vec3 p_AP = p - A;
  const double s_P = std::hypot(p_AP.x(), p_AP.y());
  const Vec3 u_h(p_AP.x() / s_P, p_AP.y() / s_P, 0.0);  // in-plane horizontal unit
  const Vec3 n(-u_h.y(), u_h.x(), 0.0);                 // plane normal, e_z x u_h
  Eigen::Matrix<double, 3, 2> lift;
  lift.col(0) = u_h;
  lift.col(1) = Vec3::UnitZ();

  // d H / d P in plane coordinates (zero where H is fixed in the plane).
  const Mat2 dH_dP = pulley_centre_derivative(pulley, Vec2(s_P, p_AP.z()));

  const Vec2 u(lift.transpose() * geometry.u_E);
  const Vec2 u_KC(lift.transpose() * (C - geometry.K) / geometry.l_d);

  CableDerivatives out;
  const Vec2 grad_plane = u - dH_dP.transpose() * (u + u_KC);
  out.grad_L_TE = (lift * grad_plane).transpose();
  const Mat2 du_plane =
      (Mat2::Identity() - u * u.transpose()) * (Mat2::Identity() - dH_dP) / geometry.l_E;
  out.du_E_dp = lift * du_plane * lift.transpose() + (u.x() / s_P) * n * n.transpose();
  return out;
}

CableDerivatives cable_derivatives(const CableMount& mount, const PulleyDesign& pulley, const Vec3& p,
                                   const CableGeometry<double>& geometry) {
  if (mount.vertical) return cable_derivatives(mount.A, mount.C, pulley, p, geometry);
  CableGeometry<double> local = geometry;
  local.H = mount.local<double>(geometry.H);
  local.K = mount.local<double>(geometry.K);
  local.D = mount.local<double>(geometry.D);
  local.u_E = mount.to_local * geometry.u_E;
  const Mat3& Q = mount.to_local;
  CableDerivatives d = cable_derivatives(mount.A, mount.local_winch(), pulley, mount.local<double>(p), local);
  d.grad_L_TE = d.grad_L_TE * Q;
  d.du_E_dp = Q.transpose() * d.du_E_dp * Q;
  return d;
}

}  // namespace cdpr::core
