#pragma once
// The pulley concept (paper §2.2, MODEL.md §3): which joint, its dimensions, where the
// sheave centre sits in the pulley plane and how it moves, and what a valid design is.
// Everything that depends on the joint is here, in exhaustive switches without a default:
// a new Joint value is a compile error (-Werror=switch) until every function handles it.

#include <Eigen/Core>
#include <array>
#include <stdexcept>
#include <string>

#include "core/support/enum_names.hpp"
#include "core/math/scalar.hpp"

namespace cdpr::core {

/// Pulley architecture: none = fixed exit point A_i (standard model), sr = single revolute
/// (swivel) joint, dr = double revolute (universal) joint.
enum class Joint { kNone, kSR, kDR };

/// File and command-line spelling of every joint.
inline constexpr auto kJointNames =
    enum_names(std::pair{Joint::kNone, "none"}, std::pair{Joint::kSR, "sr"}, std::pair{Joint::kDR, "dr"});
static_assert(kJointNames.complete(), "name every Joint in kJointNames");

/// Every joint, for loops and messages.
inline constexpr std::array<Joint, kJointNames.entries.size()> kJoints = kJointNames.values();

/// "none", "sr" or "dr": file and command-line spelling.
inline std::string to_string(Joint joint) { return kJointNames.name(joint); }
/// "none", "SR" or "DR": the paper's spelling, for titles and reports.
std::string display_name(Joint joint);
/// Parses "none", "sr" or "dr" (case-insensitive). @throws std::invalid_argument otherwise.
Joint parse_joint(const std::string& text);

/// Pulley geometry shared by every cable: lever arm h = |A_i H_i| and sheave radius r_p, m.
struct PulleyDesign {
  Joint joint = Joint::kSR;
  double lever_arm = 0.100;  ///< h, m
  double radius = 0.0665;    ///< r_p, m
};

[[noreturn]] void unknown_joint(Joint joint);

/// False for joint none (a fixed exit point, h = r_p = 0), true for a sheave on a lever arm.
inline bool has_dimensions(Joint joint) {
  switch (joint) {
    case Joint::kNone: return false;
    case Joint::kSR:
    case Joint::kDR: return true;
  }
  unknown_joint(joint);
}

/// The lever arm and radius the geometry uses: 0 for joint none (fixed exit points).
inline double effective_lever_arm(const PulleyDesign& pulley) { return has_dimensions(pulley.joint) ? pulley.lever_arm : 0.0; }
inline double effective_radius(const PulleyDesign& pulley) { return has_dimensions(pulley.joint) ? pulley.radius : 0.0; }

/// True when the sheave centre moves in the pulley plane with the platform (DR: the lever
/// arm follows the cable), false when it is fixed in the plane (SR, none).
inline bool centre_moves_in_plane(Joint joint) {
  switch (joint) {
    case Joint::kNone:
    case Joint::kSR: return false;
    case Joint::kDR: return true;
  }
  unknown_joint(joint);
}

/// True when the joint has the exact-equilibrium option of MODEL.md §3 (DR only).
inline bool has_exact_equilibrium(Joint joint) {
  switch (joint) {
    case Joint::kNone:
    case Joint::kSR: return false;
    case Joint::kDR: return true;
  }
  unknown_joint(joint);
}

/// Checks the design: for none, h = r_p = 0; for sr and dr, r_p > 0 and h >= r_p.
/// @throws std::invalid_argument naming the value and the limit.
void validate(const PulleyDesign& pulley);

/// Sheave centre H in the plane coordinates (s, z) of the pulley plane, relative to A, for a
/// platform at P (MODEL.md §3): the origin for none, (h, 0) for SR; for DR h times the unit
/// bisector of the rays A->C (straight down) and A->P, the paper's equilibrium.
template <typename T>
Vec2T<T> pulley_centre(const PulleyDesign& pulley, const Vec2T<T>& P) {
  using std::sqrt;
  switch (pulley.joint) {
    case Joint::kNone: return Vec2T<T>(T(0.0), T(0.0));
    case Joint::kSR: return Vec2T<T>(T(pulley.lever_arm), T(0.0));
    case Joint::kDR: {
      const Vec2T<T> p_hat = P / sqrt(P.squaredNorm());
      const Vec2T<T> w = Vec2T<T>(T(0.0), T(-1.0)) + p_hat;
      return pulley.lever_arm * (w / sqrt(w.squaredNorm()));  // h * unit(w), rounding as before
    }
  }
  unknown_joint(pulley.joint);
}

/// d H / d P of pulley_centre in plane coordinates (zero where the centre is fixed).
Eigen::Matrix2d pulley_centre_derivative(const PulleyDesign& pulley, const Eigen::Vector2d& P);

}  // namespace cdpr::core
