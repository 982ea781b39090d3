#include "studies/sag/sag_study.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/model/parameters.hpp"

namespace cdpr::studies {

double steel_rope_linear_mass(double diameter) {
  constexpr double kSteelDensity = 7850.0, kFillFactor = 0.634;
  return kFillFactor * kSteelDensity * M_PI * diameter * diameter / 4.0;
}

void validate(const SagSettings& s) {
  if (s.n < 2) throw std::invalid_argument(fmt::format("--n = {} must be at least 2", s.n));
  for (double l : s.limits) {
    if (!(l > 0.0) || !std::isfinite(l)) throw std::invalid_argument(fmt::format("a displacement limit of {} m must be > 0", l));
  }
}

namespace {

struct CaseSpec {
  std::string label, preset;
  core::Joint joint;
  double scale;
};

core::Robot case_robot(const CaseSpec& spec) {
  core::Robot robot = core::preset_robot(spec.preset);
  robot.pulley.joint = spec.joint;
  if (spec.scale != 1.0) {
    core::EvaluationOptions unused;
    core::Parameter("frame.scale", robot.cable_count()).apply(spec.scale, &robot, &unused);
  }
  robot.cable.linear_mass = steel_rope_linear_mass(robot.cable.diameter);
  return robot;
}

double mean_of(std::vector<double> v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return v.empty() ? std::nan("") : sum / static_cast<double>(v.size());
}

void compare(const SagSettings& s, SagCase* c) {
  std::vector<double> moved, e_straight, e_catenary;
  c->beyond.assign(s.limits.size(), 0);
  for (std::size_t k = 0; k < c->straight.size(); ++k) {
    const PointRecord &a = c->straight[k], &b = c->catenary[k];
    const bool both = a.feasible() && b.feasible();
    c->displacement.push_back(both ? (b.p - a.p).norm() : std::nan(""));
    if (!both) continue;
    moved.push_back(c->displacement.back());
    e_straight.push_back(a.error);
    e_catenary.push_back(b.error);
    c->max_orientation_change = std::max(c->max_orientation_change, std::abs(b.orientation_error - a.orientation_error));
    for (std::size_t l = 0; l < s.limits.size(); ++l) c->beyond[l] += moved.back() > s.limits[l];
  }
  c->both_feasible = moved.size();
  c->mean_straight = mean_of(e_straight);
  c->mean_catenary = mean_of(e_catenary);
  if (moved.empty()) return;
  std::sort(moved.begin(), moved.end());
  c->max_displacement = moved.back();
  c->median_displacement = moved[moved.size() / 2];
}

SagCase run_case(const StudyContext& ctx, const SagSettings& s, const CaseSpec& spec, int k) {
  SagCase c;
  c.label = spec.label;
  c.robot = case_robot(spec);
  const StudyContext base = ctx.with_robot(c.robot);
  for (const core::CableShape shape : {core::CableShape::kStraight, core::CableShape::kCatenary}) {
    StudyContext run = base.in(fmt::format("{}/case{}_{}", ctx.out_dir, k, core::to_string(shape)));
    run.options.model.cable_shape = shape;
    const PlaneResult plane = compute_plane(run, {std::nullopt, s.n});
    c.plane_z = plane.summary.z;
    c.grid = plane.summary.grid;
    (shape == core::CableShape::kStraight ? c.straight : c.catenary) = plane.records;
  }
  compare(s, &c);
  if (ctx.log) {
    fmt::print(*ctx.log, "{} ({:.4f} kg/m): moved {:.3f} mm median, {:.3f} mm largest; > 1 mm at {} of {} nodes\n", c.label,
               c.robot.cable.linear_mass, 1e3 * c.median_displacement, 1e3 * c.max_displacement,
               c.beyond.empty() ? 0 : c.beyond[0], c.both_feasible);
  }
  return c;
}

}  // namespace

SagResult run_sag(const StudyContext& ctx, const SagSettings& s) {
  validate(s);
  const std::vector<CaseSpec> specs = {{"CDPR4 SR", "cdpr4", core::Joint::kSR, 1.0},
                                       {"CDPR4 DR", "cdpr4", core::Joint::kDR, 1.0},
                                       {"CoGiRo SR", "cogiro", core::Joint::kSR, 1.0},
                                       {"CoGiRo DR", "cogiro", core::Joint::kDR, 1.0},
                                       {"CoGiRo SR, 2x", "cogiro", core::Joint::kSR, 2.0},
                                       {"CoGiRo SR, 4x", "cogiro", core::Joint::kSR, 4.0}};
  SagResult result;
  result.settings = s;
  for (std::size_t k = 0; k < specs.size(); ++k) result.cases.push_back(run_case(ctx, s, specs[k], static_cast<int>(k) + 1));
  return result;
}

}  // namespace cdpr::studies
