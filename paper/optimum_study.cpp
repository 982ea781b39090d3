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

// The global index of the problem's robot with a pulley of `joint`, recording every evaluation.
class IndexEvaluator {
 public:
  IndexEvaluator(const StudyContext& ctx, const OptimumProblem& problem, const core::AxisBox& rw_c,
                 const studies::IndexSettings& settings, core::Joint joint, JointOptimum* out)
      : ctx_(ctx), problem_(problem), rw_c_(rw_c), settings_(settings), joint_(joint), out_(out) {}

  double operator()(double r_p, double h) const {
    const StudyContext run = ctx_.with_robot(problem_.robot({joint_, h, r_p}));
    const std::string name = fmt::format("optimum_{}_rp{:.6g}_h{:.6g}", core::to_string(joint_), r_p * 1e3, h * 1e3);
    const studies::GlobalIndex g = studies::global_index(run, rw_c_, settings_, name);
    const std::size_t excluded = g.counts.total() - g.feasible;
    out_->evaluated.push_back({r_p, h, g.index, g.error, g.orientation_index, g.orientation_index_error, g.solves,
                               excluded, g.counts});
    out_->excluded_points += excluded;
    return g.index;
  }

 private:
  const StudyContext& ctx_;
  const OptimumProblem& problem_;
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
void search_optimum(const IndexEvaluator& index, const OptimumSettings& settings, const std::string& problem_name,
                    JointOptimum* j) {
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
    throw std::invalid_argument(fmt::format("optimum study: no finite global index of {}_{} in the field",
                                            problem_name, core::to_string(j->joint)));
  }
}

// The orientation index of the map's cells (the first evaluations, in the sweep's order), its
// loci of minima and its best node in the field; none for a point mass.
void orientation_map(JointOptimum* j) {
  JointOptimum::Orientation o;
  o.map = j->map;
  o.map.values.setConstant(std::numeric_limits<double>::quiet_NaN());
  bool any = false;
  for (const EvaluatedCell& c : j->evaluated) {
    for (std::size_t i = 0; i < o.map.x.size(); ++i) {
      for (std::size_t k = 0; k < o.map.y.size(); ++k) {
        if (o.map.x[i] != c.r_p || o.map.y[k] != c.h || !std::isfinite(c.orientation_index)) continue;
        o.map.values(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = c.orientation_index;
        any = true;
      }
    }
  }
  if (!any) return;
  o.per_r_p = fit_locus(o.map, sensitivity::MinimizeOver::kY);
  o.per_h = fit_locus(o.map, sensitivity::MinimizeOver::kX);
  const sensitivity::GridOptimum node = sensitivity::constrained_optimum(o.map, in_study_field);
  if (node.found) o.best = OptimumCandidate{"grid", node.x, node.y, node.value, std::nullopt};
  j->orientation = std::move(o);
}

JointOptimum run_joint(const StudyContext& ctx, const OptimumProblem& problem, const core::AxisBox& rw_c,
                       core::Joint joint, const OptimumSettings& settings) {
  JointOptimum j;
  j.joint = joint;
  const IndexEvaluator index(ctx, problem, rw_c, settings.index, joint, &j);
  const auto rp_grid = sensitivity::Grid1D::linspace(settings.rp_min, settings.rp_max, static_cast<std::size_t>(settings.n_rp));
  const auto h_grid = sensitivity::Grid1D::linspace(settings.h_min, settings.h_max, static_cast<std::size_t>(settings.n_h));
  // Each cell runs the parallel engine itself: cells go one after the other.
  j.map = sensitivity::sweep_2d(rp_grid, h_grid, index, [](double r_p, double h) { return h >= r_p; },
                                sensitivity::serial_for());
  j.per_r_p = fit_locus(j.map, sensitivity::MinimizeOver::kY);  // for each r_p, the best h
  j.per_h = fit_locus(j.map, sensitivity::MinimizeOver::kX);    // for each h, the best r_p
  j.locus = settings.locus;
  j.line = (settings.locus == Locus::kPerRp ? j.per_r_p : j.per_h).line;
  orientation_map(&j);
  search_optimum(index, settings, problem.robot_name, &j);
  return j;
}

}  // namespace

OptimumProblem paper_optimum_problem(const core::Robot& base) {
  return {"CDPR4", [base](const core::PulleyDesign& pulley) { return paper_cdpr4(base, pulley); },
          paper_experiment(base), std::nullopt, {core::Joint::kSR, core::Joint::kDR}};
}

OptimumResult run_optimum(const StudyContext& ctx, const OptimumProblem& problem, const OptimumSettings& settings) {
  validate(ctx, settings);
  OptimumResult result;
  if (problem.rw_c) {
    result.rw_c = *problem.rw_c;
  } else {
    studies::ExperimentResult plan;
    studies::common_workspace(ctx, problem.experiment, settings.rw_max, &plan);
    result.rw_c = plan.rw_c;
  }
  result.index = settings.index;
  result.every_cable = studies::every_cable_equilibrium(ctx);
  for (core::Joint joint : problem.joints) result.joints.push_back(run_joint(ctx, problem, result.rw_c, joint, settings));
  return result;
}

OptimumResult run_optimum(const StudyContext& ctx, const OptimumSettings& settings) {
  return run_optimum(ctx, paper_optimum_problem(ctx.robot), settings);
}

}  // namespace cdpr::paper
