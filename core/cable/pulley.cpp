#include "core/cable/pulley.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>

namespace cdpr::core {

void unknown_joint(Joint joint) {
  throw std::logic_error(fmt::format("unknown pulley joint value {}", static_cast<int>(joint)));
}

std::string display_name(Joint joint) {
  switch (joint) {
    case Joint::kNone: return "none";
    case Joint::kSR: return "SR";
    case Joint::kDR: return "DR";
  }
  unknown_joint(joint);
}

Joint parse_joint(const std::string& text) {
  std::string lower = text;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (const std::optional<Joint> joint = kJointNames.find(lower)) return *joint;
  return parse_enum(kJointNames, text, "joint");  // throws, naming the choices
}

void validate(const PulleyDesign& pulley) {
  switch (pulley.joint) {
    case Joint::kNone:
      if (pulley.lever_arm != 0.0 || pulley.radius != 0.0) {
        throw std::invalid_argument(fmt::format(
            "joint none models fixed exit points: lever arm h = {} m and radius r_p = {} m must be 0",
            pulley.lever_arm, pulley.radius));
      }
      return;
    case Joint::kSR:
    case Joint::kDR:
      if (!std::isfinite(pulley.radius) || pulley.radius <= 0.0) {
        throw std::invalid_argument(
            fmt::format("pulley.radius r_p = {} must be finite and > 0", pulley.radius));
      }
      if (!std::isfinite(pulley.lever_arm) || pulley.lever_arm < pulley.radius) {
        throw std::invalid_argument(fmt::format(
            "pulley lever arm h = {} m must be at least the radius r_p = {} m", pulley.lever_arm,
            pulley.radius));
      }
      return;
  }
  unknown_joint(pulley.joint);
}

Eigen::Matrix2d pulley_centre_derivative(const PulleyDesign& pulley, const Eigen::Vector2d& P) {
  using Mat2 = Eigen::Matrix2d;
  using Vec2 = Eigen::Vector2d;
  switch (pulley.joint) {
    case Joint::kNone:
    case Joint::kSR: return Mat2::Zero();
    case Joint::kDR: {
      const double norm_P = P.norm();
      const Vec2 p_hat = P / norm_P;
      const Vec2 w = Vec2(0.0, -1.0) + p_hat;
      const double norm_w = w.norm();
      const Vec2 b = w / norm_w;
      return pulley.lever_arm * (Mat2::Identity() - b * b.transpose()) / norm_w *
             (Mat2::Identity() - p_hat * p_hat.transpose()) / norm_P;
    }
  }
  unknown_joint(pulley.joint);
}

}  // namespace cdpr::core
