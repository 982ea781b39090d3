#pragma once
// One cable of a robot with sag (docs/sag.md): over an SR pulley's sheave, a DR pulley's (its
// lever arm on the paper's bisector of the rays A -> C and A -> P, or on the exact one of the
// cable's own directions) or from a fixed exit point,
// the useful part from
// the tangent point D to the platform's point P an elastic catenary in the pulley plane,
// leaving the sheave tangentially; the tension continuous over the frictionless sheave; the
// dead part from the winch C to the sheave's tangent point K straight, its tension falling by
// its own weight towards C. Given P and the cable's unstretched length, the cable's leaving
// angle, forces and useful unstretched length solve four equations (Newton, Jet derivatives).

#include "core/cable/elastic_catenary.hpp"
#include "core/robot/robot.hpp"
#include "core/math/rotation.hpp"

namespace cdpr::core {

struct SaggingCable {
  CatenaryStatus status = CatenaryStatus::kNotConverged;
  double theta_D = 0.0;          ///< angle of H D in the pulley plane (MODEL.md §3), rad
  CatenaryForces forces;         ///< the catenary's H and V_e at P, N
  double useful_unstretched = 0.0;  ///< L_u, m
  double tension_at_sheave = 0.0;   ///< T_D, N: along the wound part
  Vec3 D = Vec3::Zero();            ///< the tangent point, m
  Vec3 K = Vec3::Zero();            ///< where the cable arrives on the sheave from the winch, m
  Vec3 sheave_centre = Vec3::Zero();  ///< H, m
  /// -(sigma H u + V_e e_z), N: sigma = +1, or -1 where the cable leaves the sheave's inner side
  /// (the platform nearer the swivel axis than D).
  Vec3 force_on_platform = Vec3::Zero();
  Vec3 force_on_sheave = Vec3::Zero();    ///< the catenary's pull on D, sigma H u + (V_e - w L_u) e_z, N
  /// d force_on_platform / dP, N/m (implicit function theorem; converged cables only).
  Mat3 force_jacobian = Mat3::Zero();
  Eigen::Vector4d unknowns = Eigen::Vector4d::Zero();  ///< (theta_D, H, V_e, L_u): a warm start near P
  /// d unknowns / dP (converged cables only): a nearby solve starts from the tangent's prediction.
  Eigen::Matrix<double, 4, 3> unknowns_by_P = Eigen::Matrix<double, 4, 3>::Zero();
  Vec3 P = Vec3::Zero();  ///< where the cable was solved, m
  int iterations = 0;
  double residual = 0.0;  ///< largest |equation| (m; the tangency in rad)
};

/// Cable i of `robot` (SR, DR, or a fixed exit point: joint none, D = A) reaching P with unstretched length `unstretched` (m: the
/// command plus the offset) and weight `weight_per_length` (N per metre of unstretched cable).
/// Not converged where P or C is inside the sheave, or Newton fails. Where P is nearer the swivel axis
/// than D (the cable leaving the sheave's inner side), the catenary is mirrored in the plane.
/// `near`: a converged solve nearby (Newton starts at its first-order prediction for P, then
/// at `near` itself, then from the straight cable). `exact_dr`: a DR pulley's lever arm bisects K -> C
/// and the catenary's own direction at D (the exact universal joint, MODEL.md §3's option).
/// @throws std::invalid_argument for a negative or non-finite weight, or
///         an unstretched length that is not finite and > 0.
SaggingCable sagging_cable(const Robot& robot, int i, const Vec3& P, double unstretched, double weight_per_length,
                           const SaggingCable* near = nullptr, bool exact_dr = false);

/// The catenary's largest distance from its chord D P, m (0 for a weightless or unconverged
/// cable): `c` solved for P with this cable's E S and weight per length.
double catenary_sag(const SaggingCable& c, const Vec3& P, double axial_stiffness, double weight_per_length);

}  // namespace cdpr::core
