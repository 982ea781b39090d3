#include "core/robot/frame.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace cdpr::core {

namespace {

constexpr double kTolerance = 1e-9;  // m

std::vector<Eigen::Vector2d> top_view(const Robot& robot) {
  std::vector<Eigen::Vector2d> points;
  for (const Vec3& a : robot.pulleys) points.emplace_back(a.x(), a.y());
  return points;
}

}  // namespace

Frame::Frame(const Robot& robot) : robot_name_(robot.name), top_(top_view(robot)) {
  floor_ = robot.winches.front().z();
  for (const Vec3& c : robot.winches) floor_ = std::min(floor_, c.z());
  if (robot.floor) floor_ = *robot.floor;
  ceiling_ = robot.pulleys.front().z();
  for (const Vec3& a : robot.pulleys) ceiling_ = std::min(ceiling_, a.z());
  if (robot.ceiling) ceiling_ = *robot.ceiling;
  box_min_ = box_max_ = robot.pulleys.front();
  centre_ = Vec3::Zero();
  for (const Vec3& a : robot.pulleys) {
    box_min_ = box_min_.cwiseMin(a);
    box_max_ = box_max_.cwiseMax(a);
    centre_ += a;
  }
  centre_ /= static_cast<double>(robot.pulleys.size());
  box_min_.z() = floor_;
  box_max_.z() = ceiling_;
}

bool Frame::contains(const Vec3& p) const {
  if (!p.allFinite()) return false;
  if (p.z() < floor_ - kTolerance || p.z() > ceiling_ + kTolerance) return false;
  return top_.contains({p.x(), p.y()}, kTolerance);
}

void Frame::require(const Vec3& p) const {
  if (!p.allFinite()) {
    throw std::invalid_argument(
        fmt::format("point ({}, {}, {}) has a non-finite coordinate", p.x(), p.y(), p.z()));
  }
  if (p.z() < floor_ - kTolerance || p.z() > ceiling_ + kTolerance) {
    throw std::invalid_argument(
        fmt::format("point z = {} m is outside the frame of robot \"{}\": limits [{}, {}] m",
                    p.z(), robot_name_, floor_, ceiling_));
  }
  if (!contains(p)) {
    throw std::invalid_argument(fmt::format(
        "point ({}, {}) m is outside the top view of robot \"{}\" (the convex hull of its pulleys)",
        p.x(), p.y(), robot_name_));
  }
}

}  // namespace cdpr::core
