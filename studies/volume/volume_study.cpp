#include "studies/volume/volume_study.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <limits>

#include "core/robot/frame.hpp"

namespace cdpr::studies {

core::GridSpec cell_grid(const core::Vec3& lo, const core::Vec3& hi, double spacing,
                         double* cell_volume) {
  if (!(spacing > 0.0) || !std::isfinite(spacing)) {
    throw std::invalid_argument(fmt::format("volume spacing = {} m must be > 0", spacing));
  }
  core::GridSpec grid;
  for (int k = 0; k < 3; ++k) {
    const double extent = hi[k] - lo[k];
    if (!(extent > 0.0)) {
      throw std::invalid_argument(fmt::format("volume box is empty on axis {}: [{}, {}] m",
                                              "xyz"[k], lo[k], hi[k]));
    }
    grid.n[k] = static_cast<int>(std::ceil(extent / spacing - 1e-9));
    grid.spacing[k] = extent / grid.n[k];
    grid.origin[k] = lo[k] + 0.5 * grid.spacing[k];
  }
  if (cell_volume) *cell_volume = grid.spacing.prod();
  return grid;
}

std::string volume_key(const VolumeSettings& v) {
  return fmt::format("volume cell {} limits {} orientation {} check {} curve {} {} {} {} csv {} rule {} level {} spread {} {}",
                     v.spacing, fmt::join(v.limits, ","), fmt::join(v.orientation_limits, ","), v.convergence_check,
                     v.curve_max, v.curve_step, v.orientation_curve_max, v.orientation_curve_step, v.write_csv,
                     to_string(v.rule), v.coarse_level, v.spread, v.orientation_spread);
}

namespace {

// lim = 0, step, ... up to max.
std::vector<double> curve_limits(double max, double step) {
  std::vector<double> limits;
  const int steps = static_cast<int>(std::floor(max / step + 1e-9));
  for (int i = 0; i <= steps; ++i) limits.push_back(i * step);
  return limits;
}

}  // namespace

AdaptiveRule adaptive_rule(const VolumeSettings& settings) {
  AdaptiveRule rule;
  rule.coarse_level = settings.coarse_level;
  rule.limits = settings.limits;
  rule.orientation_limits = settings.orientation_limits;
  rule.spread = settings.spread;
  rule.orientation_spread = settings.orientation_spread;
  rule.estimated_limits = curve_limits(settings.curve_max, settings.curve_step);
  return rule;
}

void validate(const StudyContext& ctx, const VolumeSettings& settings) {
  if (settings.limits.empty()) throw std::invalid_argument("volume study: give at least one --limit");
  for (double limit : settings.limits) {
    if (!(limit >= 0.0) || !std::isfinite(limit)) {
      throw std::invalid_argument(fmt::format("volume --limit = {} m must be >= 0", limit));
    }
  }
  for (double limit : settings.orientation_limits) {
    if (!(limit >= 0.0) || !std::isfinite(limit)) {
      throw std::invalid_argument(fmt::format("volume --orientation-limit = {} rad must be >= 0", limit));
    }
  }
  if (!settings.orientation_limits.empty() && !ctx.robot.rigid_platform()) {
    throw std::invalid_argument(fmt::format("volume --orientation-limit: robot \"{}\" is a point mass, its "
                                            "orientation is not a result (give a rigid platform)", ctx.robot.name));
  }
  if (!(settings.curve_step > 0.0) || !(settings.curve_max >= 0.0) || !(settings.orientation_curve_step > 0.0) ||
      !(settings.orientation_curve_max >= 0.0)) {
    throw std::invalid_argument("volume study: the R_V curve needs step > 0 and max >= 0");
  }
  if (!(settings.spacing > 0.0) || !std::isfinite(settings.spacing)) {
    throw std::invalid_argument(fmt::format("volume spacing = {} m must be > 0", settings.spacing));
  }
  if (settings.rule == VolumeRule::kAdaptive) validate(adaptive_rule(settings));
  const core::Frame frame(ctx.robot);
  const core::Vec3 extent = frame.box_max() - frame.box_min();
  double cells = 1.0;
  for (int k = 0; k < 3; ++k) cells *= std::ceil(extent[k] / settings.spacing);
  ctx.require_memory(fmt::format("volume grid at {} m cells", settings.spacing), cells);
}

namespace {

LimitedVolume limited(const CellField& field, double cell_volume, double V_T, double limit, ErrorMeasure measure) {
  LimitedVolume v;
  v.limit = limit;
  v.V_L = limited_volume(field, cell_volume, limit, measure);
  v.R_V = v.V_L / V_T;
  double z_lo = std::numeric_limits<double>::infinity(), z_hi = -z_lo;
  for (std::size_t i = 0; i < field.values.size(); ++i) {
    const CellValue& c = field.values[i];
    if (!c.feasible() || c.measured(measure) > limit) continue;
    const double z = field.grid.node(i).z();
    z_lo = std::min(z_lo, z), z_hi = std::max(z_hi, z);
  }
  if (v.V_L > 0) v.z_range = std::make_pair(z_lo, z_hi);
  return v;
}

// R_V(lim) for lim = 0, step, ... up to max.
std::vector<std::pair<double, double>> rv_curve(const CellField& field, double cell_volume, double V_T, double max,
                                                double step, ErrorMeasure measure) {
  std::vector<std::pair<double, double>> curve;
  for (double limit : curve_limits(max, step)) {
    curve.emplace_back(limit, limited_volume(field, cell_volume, limit, measure) / V_T);
  }
  return curve;
}

// The cells by the settings' rule; `report` (optional) receives how.
CellField volume_field(const StudyContext& ctx, const VolumeSettings& settings, const std::string& name,
                       const core::GridSpec& grid, VolumeRuleReport* report) {
  std::optional<AdaptiveCheck> check;
  CellField field = settings.rule == VolumeRule::kCount
                        ? counted_field(ctx, name, grid)
                        : adaptive_field(ctx, name, grid, adaptive_rule(settings), report ? &check.emplace() : nullptr);
  if (report) *report = {settings.rule, field.solved(), check};
  return field;
}

// A column through the centre, floor to ceiling, which every V_L boundary crosses (the error
// varies most with height): counted at the study spacing and at half of it, the change says
// how far the count has converged.
VolumeConvergence convergence_check(const StudyContext& ctx, const VolumeSettings& settings) {
  const core::Frame frame(ctx.robot);
  const core::Vec3 lo = frame.box_min(), hi = frame.box_max();
  const core::Vec3& centroid = frame.centre();
  const double half_side = std::min(0.5, 0.1 * std::min(hi.x() - lo.x(), hi.y() - lo.y()));
  VolumeConvergence check;
  check.box_min = core::Vec3(centroid.x() - half_side, centroid.y() - half_side, lo.z());
  check.box_max = core::Vec3(centroid.x() + half_side, centroid.y() + half_side, hi.z());
  std::vector<CellField> levels;
  std::vector<double> cell_volumes;
  for (double spacing : {settings.spacing, settings.spacing / 2}) {
    double v = 0.0;
    const core::GridSpec sub = cell_grid(check.box_min, check.box_max, spacing, &v);
    levels.push_back(volume_field(ctx, settings, fmt::format("volume_check_{:g}", spacing), sub, nullptr));
    cell_volumes.push_back(v);
  }
  const double box_volume = (check.box_max - check.box_min).prod();
  for (double limit : settings.limits) {
    check.fractions.emplace_back(limited_volume(levels[0], cell_volumes[0], limit) / box_volume,
                                 limited_volume(levels[1], cell_volumes[1], limit) / box_volume);
  }
  return check;
}

}  // namespace

VolumeResult compute_volume(const StudyContext& ctx, const VolumeSettings& settings) {
  validate(ctx, settings);
  const core::Frame frame(ctx.robot);
  VolumeResult result;
  VolumeSummary& s = result.summary;
  double cell_volume = 0.0;
  const core::GridSpec grid = cell_grid(frame.box_min(), frame.box_max(), settings.spacing, &cell_volume);
  result.field = volume_field(ctx, settings, "volume", grid, &s.rule);
  const CellField& field = result.field;
  s.configuration = ctx.configuration();
  s.V_T = frame.volume();
  s.counts = count_cells(field.values);
  s.V_T_counted = static_cast<double>(field.values.size() - s.counts.of(PointStatus::kOutsideFrame)) * cell_volume;
  s.feasible_volume = static_cast<double>(s.counts.feasible()) * cell_volume;
  s.cell = grid.spacing;
  s.cells = grid.n;
  for (double limit : settings.limits) s.limits.push_back(limited(field, cell_volume, s.V_T, limit, ErrorMeasure::kPosition));
  for (double limit : settings.orientation_limits) {
    s.orientation_limits.push_back(limited(field, cell_volume, s.V_T, limit, ErrorMeasure::kOrientation));
  }
  s.curve = rv_curve(field, cell_volume, s.V_T, settings.curve_max, settings.curve_step, ErrorMeasure::kPosition);
  if (ctx.robot.rigid_platform()) {
    s.orientation_curve = rv_curve(field, cell_volume, s.V_T, settings.orientation_curve_max,
                                   settings.orientation_curve_step, ErrorMeasure::kOrientation);
  }
  if (settings.convergence_check) s.convergence = convergence_check(ctx, settings);
  return result;
}

}  // namespace cdpr::studies
