// Sobol' indices of a response written in C++: the pose error of a four-cable robot at one
// pose, as its pulleys (h, r_p) and its cables' Young's modulus E vary over ranges.
#include <cdpr/core/three_cable/point_evaluation.hpp>
#include <cdpr/sensitivity/sobol_indices.hpp>
#include <cmath>
#include <cstdio>

using namespace cdpr;

// The response: h, r_p and E from a point u of the unit cube.
double error_at(const Eigen::RowVectorXd& u) {
  core::Robot robot;
  robot.name = "my_robot";
  robot.pulleys = {{-3, -2, 3}, {3, -2, 3}, {3, 2, 3}, {-3, 2, 3}};
  robot.winches = {{-3, -2, 0}, {3, -2, 0}, {3, 2, 0}, {-3, 2, 0}};
  robot.pulley = {core::Joint::kSR, 0.10 + 0.05 * u[0], 0.03 + 0.06 * u[1]};
  robot.cable.young_modulus = 80e9 + 40e9 * u[2];
  const core::PointResult point = core::evaluate_point(robot, {1.5, 1.0, 1.5}, {});
  return point.feasible() ? point.chosen().error : NAN;  // sobol_indices refuses a NaN by name
}

int main() {
  const sensitivity::SaltelliDesign design = sensitivity::saltelli_design(512, 3);
  const Eigen::MatrixXd points = design.points();
  Eigen::VectorXd y(points.rows());
  for (Eigen::Index k = 0; k < points.rows(); ++k) y[k] = error_at(points.row(k));
  const sensitivity::SobolResult result = sensitivity::sobol_indices(design, y);
  std::printf("error at (1.5, 1, 1.5): mean %.3f mm over %zu evaluations\n", result.mean * 1e3, design.size());
  const char* names[] = {"h", "r_p", "E"};
  for (int i = 0; i < 3; ++i) {
    const sensitivity::SobolIndex& s = result.indices[static_cast<std::size_t>(i)];
    std::printf("%-4s S %.3f [%.3f, %.3f]  ST %.3f [%.3f, %.3f]\n", names[i], s.S, s.S_low, s.S_high, s.ST, s.ST_low,
                s.ST_high);
  }
}
