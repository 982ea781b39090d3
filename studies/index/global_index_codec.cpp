#include <nlohmann/json.hpp>

#include "studies/index/global_index.hpp"
#include "studies/output/json_output.hpp"

namespace cdpr::studies {

std::string encode(const GlobalIndex& g) {
  return nlohmann::json{{"rule", to_string(g.rule)},
                        {"index", number_or_null(g.index)},
                        {"orientation_index", number_or_null(g.orientation_index)},
                        {"orientation_index_error", number_or_null(g.orientation_index_error)},
                        {"error", number_or_null(g.error)},
                        {"solves", g.solves},
                        {"set_solves", g.set_solves},
                        {"feasible", g.feasible},
                        {"feasible_fraction", g.feasible_fraction},
                        {"statuses", status_counts_json(g.counts)},
                        {"infeasible", g.infeasible}}
      .dump();
}

void decode(const std::string& text, GlobalIndex* g) {
  const nlohmann::json j = nlohmann::json::parse(text);
  g->rule = parse_index_rule(j.at("rule"));
  g->index = number_or_nan(j.at("index"));
  g->orientation_index = number_or_nan(j.at("orientation_index"));
  g->orientation_index_error = number_or_nan(j.at("orientation_index_error"));
  g->error = number_or_nan(j.at("error"));
  g->solves = j.at("solves");
  g->set_solves = j.at("set_solves");
  g->feasible = j.at("feasible");
  g->feasible_fraction = j.at("feasible_fraction");
  g->counts = status_counts_from_json(j.at("statuses"));
  g->infeasible = j.at("infeasible").get<std::vector<std::size_t>>();
}

}  // namespace cdpr::studies
