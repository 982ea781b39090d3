#include "core/robot/random_points.hpp"

#include <algorithm>
#include <stdexcept>

namespace cdpr::core {

namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace

double keyed_uniform(std::uint64_t seed, std::uint64_t index, std::uint64_t draw) {
  const std::uint64_t h = splitmix64(splitmix64(splitmix64(seed) ^ index) ^ draw);
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

std::vector<Vec3> random_frame_points(const Robot& robot, int count, std::uint64_t seed,
                                      double margin) {
  Vec3 lo = robot.pulleys.front(), hi = lo;
  for (const Vec3& a : robot.pulleys) {
    lo = lo.cwiseMin(a);
    hi = hi.cwiseMax(a);
  }
  for (const Vec3& c : robot.winches) lo.z() = std::min(lo.z(), c.z());
  std::vector<Vec3> points;
  points.reserve(static_cast<std::size_t>(std::max(count, 0)));
  for (std::uint64_t index = 0; static_cast<int>(points.size()) < count; ++index) {
    Vec3 p;
    for (int k = 0; k < 3; ++k) {
      p[k] = lo[k] + margin + (hi[k] - lo[k] - 2 * margin) * keyed_uniform(seed, index, k);
    }
    // Keep points `margin` inside the top view too: test the four horizontal neighbours.
    bool inside = inside_frame(robot, p);
    for (int k = 0; k < 4 && inside; ++k) {
      const Vec3 q = p + margin * Vec3(k == 0 ? 1 : k == 1 ? -1 : 0, k == 2 ? 1 : k == 3 ? -1 : 0, 0);
      inside = inside_frame(robot, q);
    }
    if (inside) points.push_back(p);
    if (index > 1000u * static_cast<std::uint64_t>(count) + 1000u) {
      throw std::invalid_argument("random_frame_points: the frame is too thin for the margin");
    }
  }
  return points;
}

}  // namespace cdpr::core
