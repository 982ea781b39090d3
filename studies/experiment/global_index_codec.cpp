#include <nlohmann/json.hpp>

#include "studies/experiment/global_index.hpp"
#include "studies/output/json_output.hpp"

namespace cdpr::studies {

std::string encode(const GlobalIndex& g) {
  return nlohmann::json{{"index", std::isfinite(g.index) ? nlohmann::json(g.index) : nlohmann::json()},
                        {"feasible", g.feasible},
                        {"statuses", status_counts_json(g.counts)},
                        {"infeasible", g.infeasible}}
      .dump();
}

void decode(const std::string& text, GlobalIndex* g) {
  const nlohmann::json j = nlohmann::json::parse(text);
  g->index = j.at("index").is_null() ? std::numeric_limits<double>::quiet_NaN() : j.at("index").get<double>();
  g->feasible = j.at("feasible");
  g->counts = status_counts_from_json(j.at("statuses"));
  g->infeasible = j.at("infeasible").get<std::vector<std::size_t>>();
}

}  // namespace cdpr::studies
