#pragma once
// Helpers so that the model code runs on double and on ceres::Jet (exact derivatives).

#include <ceres/jet.h>

#include <Eigen/Core>

namespace cdpr::core {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

template <typename T>
using Vec3T = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Vec2T = Eigen::Matrix<T, 2, 1>;

/// The value part of a scalar: x itself for double, the real part for a Jet.
inline double value_of(double x) { return x; }
template <typename T, int N>
double value_of(const ceres::Jet<T, N>& x) {
  return x.a;
}

}  // namespace cdpr::core
