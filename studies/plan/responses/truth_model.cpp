#include "studies/plan/responses/truth_model.hpp"

#include <nlohmann/json.hpp>

#include "core/compensation/three_cable_compensation.hpp"
#include "core/model/parameters.hpp"
#include "sensitivity/unit_designs.hpp"
#include "studies/plan/plan_distribution.hpp"
#include "studies/plan/plan_section.hpp"
#include "studies/plan/responses/response_context.hpp"

namespace cdpr::studies {

TruthModel TruthModel::parse(const Section& s) {
  TruthModel t;
  if (const toml::node* node = s.find("truth")) {
    const toml::table* table = node->as_table();
    if (!table) fail(s.source(), *node, s.key("truth"), "must be a table of parameter = { type = ..., ... }");
    const Section truth(s.source(), *table, s.key("truth"));
    for (const auto& [key, value] : *table) {
      (void)value;
      t.parameters.emplace_back(key.str());
      t.distributions.push_back(read_distribution(truth, t.parameters.back()));
    }
  }
  t.samples = static_cast<std::size_t>(s.integer_or("truth_samples", t.parameters.empty() ? 1 : 16, 1));
  t.seed = static_cast<std::uint64_t>(s.integer_or("truth_seed", 1, 0));
  return t;
}

void TruthModel::validate(const ResponseCheck& check) const {
  check_as(check.what, [&] { core::require_straight_compensation(check.ctx.options.model); });
  for (const std::string& name : parameters) {
    check_as(check.what + ": truth", [&] {
      const core::Parameter p(name, check.ctx.robot.cable_count());
      if (p.categorical()) {
        throw std::invalid_argument(name + " is a choice among labels; the truth takes numeric parameters");
      }
      if (p.entry().option()) throw std::invalid_argument(name + " is a model option, not a property of the robot");
    });
  }
}

std::vector<core::Robot> TruthModel::draws(const core::Robot& model, const core::EvaluationOptions& options) const {
  if (parameters.empty()) return std::vector<core::Robot>(samples, model);
  const Eigen::MatrixXd u = sensitivity::latin_hypercube_points(samples, static_cast<int>(parameters.size()), seed);
  std::vector<core::Robot> robots;
  for (Eigen::Index k = 0; k < u.rows(); ++k) {
    core::Robot truth = model;
    core::EvaluationOptions unused = options;
    for (std::size_t j = 0; j < parameters.size(); ++j) {
      const double value = distributions[j].quantile(u(k, static_cast<Eigen::Index>(j)));
      core::Parameter(parameters[j], model.cable_count()).apply(value, &truth, &unused);
    }
    core::validate(truth);
    robots.push_back(std::move(truth));
  }
  return robots;
}

nlohmann::json TruthModel::to_json() const {
  nlohmann::json truth = nlohmann::json::object();
  for (std::size_t j = 0; j < parameters.size(); ++j) {
    const sensitivity::Distribution& d = distributions[j];
    truth[parameters[j]] = {{"type", sensitivity::to_string(d.type)}, {"low", d.low}, {"high", d.high},
                            {"mean", d.mean},                          {"sd", d.sd}};
  }
  return {{"parameters", truth}, {"samples", samples}, {"seed", seed}};
}

}  // namespace cdpr::studies
