#include "studies/calibration/robot_perturbation.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "core/model/parameters.hpp"
#include "core/robot/random_points.hpp"

namespace cdpr::studies {

namespace {

void require_bound(double v, const char* name) {
  if (!(v >= 0.0) || !std::isfinite(v)) throw std::invalid_argument(fmt::format("{} = {} must be finite and >= 0", name, v));
}

// Moves the registry parameter `name` by `delta` (its setters keep each winch below its pulley).
void move(core::Robot* robot, const std::string& name, double delta) {
  core::EvaluationOptions options;
  const core::Parameter p(name, robot->cable_count());
  p.apply(p.value(*robot, options) + delta, robot, &options);
}

}  // namespace

core::Robot perturbed_robot(const core::Robot& nominal, const Perturbation& perturbation, std::uint64_t seed) {
  require_bound(perturbation.pulley_points, "the pulley points' bound");
  require_bound(perturbation.length_offsets, "the length offsets' bound");
  require_bound(perturbation.young_modulus, "the relative bound of E");
  core::Robot robot = nominal;
  std::uint64_t draw = 0;
  const auto symmetric = [&] { return 2.0 * core::keyed_uniform(seed, 0, draw++) - 1.0; };
  for (int i = 1; i <= robot.cable_count(); ++i) {
    for (const char* axis : {"x", "y", "z"}) move(&robot, fmt::format("pulleys[{}].{}", i, axis), perturbation.pulley_points * symmetric());
    move(&robot, fmt::format("cables[{}].length_offset", i), perturbation.length_offsets * symmetric());
    const double E = robot.young_modulus(i - 1);
    move(&robot, fmt::format("cable.young_modulus[{}]", i), E * perturbation.young_modulus * symmetric());
  }
  robot.name = nominal.name + "-perturbed";
  core::validate(robot);
  return robot;
}

}  // namespace cdpr::studies
