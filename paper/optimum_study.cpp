#include "paper/optimum_study.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <cmath>
#include <limits>

#include "paper/paper_plan.hpp"
#include "paper/paper_values.hpp"
#include "sensitivity/constrained_optimum.hpp"
#include "studies/index/global_index.hpp"

namespace cdpr::paper {

using studies::StudyContext;

const JointOptimum& OptimumResult::of(core::Joint joint) const {
  for (const JointOptimum& j : joints) {
    if (j.joint == joint) return j;
  }
  throw std::invalid_argument("optimum study: no result for joint " + core::to_string(joint));
}

void validate(const StudyContext& ctx, const OptimumSettings& settings) {
  if (settings.n_rp < 3 || settings.n_h < 3) {
    throw std::invalid_argument(fmt::format("optimum map {} x {} must be at least 3 x 3", settings.n_rp, settings.n_h));
  }
  studies::validate(ctx, studies::ExperimentSettings{settings.index, settings.rw_max});
}

namespace {

// The global index of CDPR4 with a pulley of `joint`, recording every evaluation.
class IndexEvaluator {
 public:
  IndexEvaluator(const StudyContext& ctx, const core::AxisBox& rw_c, const studies::IndexSettings& settings,
                 core::Joint joint, JointOptimum* out)
      : ctx_(ctx), rw_c_(rw_c), settings_(settings), joint_(joint), out_(out) {}

  double operator()(double r_p, double h) const {
    const StudyContext run = ctx_.with_robot(paper_cdpr4(ctx_.robot, {joint_, h, r_p}));
    const std::string name = fmt::format("optimum_{}_rp{:.6g}_h{:.6g}", core::to_string(joint_), r_p * 1e3, h * 1e3);
    const studies::GlobalIndex g = studies::global_index(run, rw_c_, settings_, name);
    const std::size_t excluded = g.counts.total() - g.feasible;
    out_->evaluated.push_back({r_p, h, g.index, g.error, g.solves, excluded, g.counts});
    out_->excluded_points += excluded;
    return g.index;
  }

 private:
  const StudyContext& ctx_;
  const core::AxisBox& rw_c_;
  const studies::IndexSettings& settings_;
  core::Joint joint_;
  JointOptimum* out_;
};

MinimaLine fit_locus(const sensitivity::Map2D& map, sensitivity::MinimizeOver over) {
  MinimaLine m;
  m.locus = sensitivity::minima_locus(map, over);
  for (const auto& point : m.locus.points) {
    if (!point.on_boundary) m.rp_interior.push_back(point.x), m.h_interior.push_back(point.y);
  }
  if (m.rp_interior.size() >= 2) m.line = sensitivity::fit_line_through_origin(m.rp_interior, m.h_interior);
  return m;
}

// The optimum in the field. The paper takes where the fitted line meets the field; the index
// grows away from the line and with r_p, so the optimum lies on the field's edge: search the
// line inside the field and the two edges nearest the origin (h = 100 mm, r_p = 35 mm) by
// golden section, and keep the best of these and of the grid nodes.
void search_optimum(const IndexEvaluator& index, const OptimumSettings& settings, JointOptimum* j) {
  const sensitivity::GridOptimum node = sensitivity::constrained_optimum(j->map, in_study_field);
  if (node.found) j->candidates.push_back({"grid", node.x, node.y, node.value, std::nullopt});
  if (settings.refine) {
    sensitivity::LineSearchOptions options;
    options.golden.tolerance = 2e-4;  // m along the search
    auto consider = [&](const std::string& label, const sensitivity::SegmentMinimum& m) {
      if (m.found) j->candidates.push_back({label, m.x, m.y, m.value, m.on_field_boundary});
    };
    const PaperTable& t = table();
    // Along the line, r_p from 30 to 100 mm: a little beyond the field's r_p range.
    constexpr double kLineRpLow = 0.030, kLineRpHigh = 0.100;
    if (j->line) {
      consider("on_line", sensitivity::minimize_on_origin_line(index, j->line->slope, kLineRpLow, kLineRpHigh,
                                                               in_study_field, options));
    }
    consider(fmt::format("on_edge_h_{:g}", t.h_low * 1e3),
             sensitivity::minimize_on_segment(index, {t.r_p_low, t.h_low}, {t.r_p_high, t.h_low}, {}, options));
    consider(fmt::format("on_edge_rp_{:g}", t.r_p_low * 1e3),
             sensitivity::minimize_on_segment(index, {t.r_p_low, t.h_low}, {t.r_p_low, t.h_high}, {}, options));
  }
  double best = std::numeric_limits<double>::infinity();
  for (const OptimumCandidate& c : j->candidates) {
    if (c.index < best) best = c.index, j->best = c;
  }
  if (!std::isfinite(best)) {
    throw std::invalid_argument(fmt::format("optimum study: no finite global index of CDPR4_{} in the field",
                                            core::to_string(j->joint)));
  }
}

JointOptimum run_joint(const StudyContext& ctx, const core::AxisBox& rw_c, core::Joint joint,
                       const OptimumSettings& settings) {
  JointOptimum j;
  j.joint = joint;
  const IndexEvaluator index(ctx, rw_c, settings.index, joint, &j);
  const auto rp_grid = sensitivity::Grid1D::linspace(settings.rp_min, settings.rp_max, static_cast<std::size_t>(settings.n_rp));
  const auto h_grid = sensitivity::Grid1D::linspace(settings.h_min, settings.h_max, static_cast<std::size_t>(settings.n_h));
  // Each cell runs the parallel engine itself: cells go one after the other.
  j.map = sensitivity::sweep_2d(rp_grid, h_grid, index, [](double r_p, double h) { return h >= r_p; },
                                sensitivity::serial_for());
  j.per_r_p = fit_locus(j.map, sensitivity::MinimizeOver::kY);  // for each r_p, the best h
  j.per_h = fit_locus(j.map, sensitivity::MinimizeOver::kX);    // for each h, the best r_p
  j.locus = settings.locus;
  j.line = (settings.locus == Locus::kPerRp ? j.per_r_p : j.per_h).line;
  search_optimum(index, settings, &j);
  return j;
}

}  // namespace

OptimumResult run_optimum(const StudyContext& ctx, const OptimumSettings& settings) {
  validate(ctx, settings);
  OptimumResult result;
  result.rw_c = plan_rw_c(ctx, settings.rw_max);
  result.index = settings.index;
  for (core::Joint joint : {core::Joint::kSR, core::Joint::kDR}) {
    result.joints.push_back(run_joint(ctx, result.rw_c, joint, settings));
  }
  return result;
}

}  // namespace cdpr::paper
