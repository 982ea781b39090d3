#include "studies/plan/plan_responses.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "core/frame.hpp"
#include "studies/index/global_index.hpp"
#include "studies/plan/expression.hpp"
#include "studies/path/path_study.hpp"
#include "studies/volume/volume_study.hpp"

namespace cdpr::studies {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double largest_error(const StudyContext& ctx, const PlanResponse& r, const std::string& tag) {
  const std::vector<PointRecord> records = ctx.evaluate(tag, index_grid(r.box, r.index.points).nodes());
  double largest = kNaN;
  for (const PointRecord& p : records) {
    if (p.feasible() && !(p.error <= largest)) largest = p.error;
  }
  return largest;
}

double r_v(const StudyContext& ctx, const PlanResponse& r) {
  VolumeSettings settings;
  settings.limits = {r.limit};
  settings.spacing = r.cell;
  settings.convergence_check = false;
  settings.write_csv = false;
  settings.curve_max = 0.0;
  return compute_volume(ctx, settings).summary.limits.front().R_V;
}

void errors_at(const StudyContext& ctx, const PlanResponse& r, const std::string& tag, bool mean,
               std::vector<double>* out) {
  const std::vector<PointRecord> records = ctx.evaluate(tag, r.at);
  double sum = 0.0;
  std::size_t feasible = 0;
  for (const PointRecord& p : records) {
    if (!mean) out->push_back(p.feasible() ? p.error : kNaN);
    if (p.feasible()) sum += p.error, ++feasible;
  }
  if (mean) out->push_back(feasible ? sum / static_cast<double>(feasible) : kNaN);
}

void measure(const StudyContext& ctx, const PlanResponse& r, const PlanDomain& domain, const Workspace& ws,
             const std::string& tag, ResponseValues* measured) {
  const std::string name = tag + "_" + r.name;
  std::vector<double>* out = &measured->values;
  switch (r.kind) {
    case ResponseKind::kGlobalIndex: {
      const GlobalIndex g = global_index(ctx, r.region_rw_c ? *domain.rw_c : r.box, r.index, name);
      out->push_back(g.index);
      measured->errors.push_back(g.error);
      measured->index_solves += g.solves;
      return;
    }
    case ResponseKind::kRwMaxVolume: out->push_back(ws.rw_max ? ws.rw_max->volume() : 0.0); break;
    case ResponseKind::kMaxError: out->push_back(largest_error(ctx, r, name)); break;
    case ResponseKind::kRV: out->push_back(r_v(ctx, r)); break;
    case ResponseKind::kErrorsAt: errors_at(ctx, r, name, false, out); break;
    case ResponseKind::kMeanErrorAt: errors_at(ctx, r, name, true, out); break;
    case ResponseKind::kPathReach: out->push_back(compute_path(ctx, {r.from, r.to, r.spacing}).summary.reached_length); break;
    case ResponseKind::kExpression: out->push_back(kNaN); break;  // once every value before it is known
  }
  measured->errors.resize(out->size(), kNaN);  // these values carry no estimated error
}

// The variables of the expression of response `upto`: the numeric factors, then the values
// of the responses before it.
std::vector<std::string> expression_variables(const Plan& plan, std::size_t upto) {
  std::vector<std::string> names;
  for (const PlanFactor& f : plan.factors) {
    if (!f.categorical()) names.push_back(f.name);
  }
  for (std::size_t r = 0; r < upto; ++r) {
    for (const std::string& v : plan.responses[r].value_names()) names.push_back(expression_variable(v));
  }
  return names;
}

void evaluate_expressions(const Plan& plan, const std::vector<double>& factors, ResponseValues* v) {
  std::size_t value = 0;
  for (std::size_t r = 0; r < plan.responses.size(); ++r) {
    const PlanResponse& response = plan.responses[r];
    if (response.kind == ResponseKind::kExpression) {
      std::vector<double> inputs;
      for (std::size_t f = 0; f < plan.factors.size(); ++f) {
        if (!plan.factors[f].categorical()) inputs.push_back(factors[f]);
      }
      inputs.insert(inputs.end(), v->values.begin(), v->values.begin() + static_cast<std::ptrdiff_t>(value));
      v->values[value] = Expression(response.expression, expression_variables(plan, r)).evaluate(inputs);
    }
    value += response.value_names().size();
  }
}

}  // namespace

ResponseValues measure_responses(const StudyContext& ctx, const Plan& plan, const PlanDomain& domain,
                                 const Workspace& workspace, const std::string& tag, const std::vector<double>& factors) {
  ResponseValues values;
  for (const PlanResponse& r : plan.responses) measure(ctx, r, domain, workspace, tag, &values);
  evaluate_expressions(plan, factors, &values);
  return values;
}

void validate_expressions(const Plan& plan) {
  for (std::size_t r = 0; r < plan.responses.size(); ++r) {
    if (plan.responses[r].kind != ResponseKind::kExpression) continue;
    try {
      Expression(plan.responses[r].expression, expression_variables(plan, r));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("{}: response \"{}\": {} (it may use the numeric factors and the "
                                              "responses listed before it)", plan.source, plan.responses[r].name, e.what()));
    }
  }
}

void validate_responses(const StudyContext& ctx, const Plan& plan) {
  const core::Frame frame(ctx.robot);
  const auto inside_box = [&](const core::Vec3& p) {
    return (p.array() >= frame.box_min().array() - 1e-9).all() && (p.array() <= frame.box_max().array() + 1e-9).all();
  };
  for (const PlanResponse& r : plan.responses) {
    const std::string what = fmt::format("response \"{}\"", r.name);
    if ((r.kind == ResponseKind::kGlobalIndex && !r.region_rw_c) || r.kind == ResponseKind::kMaxError) {
      if (!inside_box(r.box.min) || !inside_box(r.box.max)) {
        throw std::invalid_argument(fmt::format("{}: its box is not inside the frame's bounding box [{}, {}] x [{}, {}] x "
                                                "[{}, {}] m", what, frame.box_min().x(), frame.box_max().x(),
                                                frame.box_min().y(), frame.box_max().y(), frame.box_min().z(),
                                                frame.box_max().z()));
      }
    }
    if (r.kind == ResponseKind::kGlobalIndex || r.kind == ResponseKind::kMaxError) {
      const IndexSettings grid{IndexRule::kGrid, r.index.points};
      const IndexSettings& used = r.kind == ResponseKind::kGlobalIndex ? r.index : grid;
      try {
        validate(used);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(fmt::format("{}: {}", what, e.what()));
      }
      ctx.require_memory(what, index_nodes(used));
    }
    for (const core::Vec3& p : r.at) {
      try {
        frame.require(p);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(fmt::format("{}: {}", what, e.what()));
      }
    }
    if (r.kind == ResponseKind::kRV) validate(ctx, VolumeSettings{{r.limit}, r.cell, false, 0.0, 0.005, false});
    if (r.kind == ResponseKind::kPathReach) validate(ctx, PathSettings{r.from, r.to, r.spacing});
  }
}

}  // namespace cdpr::studies
