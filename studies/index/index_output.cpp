#include "studies/index/index_output.hpp"

#include <cmath>

#include "studies/output/json_output.hpp"

namespace cdpr::studies {

void add_index_json(const GlobalIndex& g, nlohmann::json* out) {
  (*out)["index"] = number_or_null(g.index);
  (*out)["index_rule"] = to_string(g.rule);
  (*out)["index_error"] = number_or_null(g.error);
  (*out)["index_solves"] = g.solves;
  (*out)["index_set_solves"] = g.set_solves;
  (*out)["averaged_points"] = g.feasible;
  (*out)["feasible_fraction"] = g.feasible_fraction;
  (*out)["statuses"] = status_counts_json(g.counts);
}

nlohmann::json index_settings_json(const IndexSettings& settings, bool every_cable) {
  nlohmann::json out = {{"rule", to_string(settings.rule)}, {"nodes", index_points(settings, every_cable)},
                      {"description", describe(settings, every_cable)}};
  switch (settings.rule) {
    case IndexRule::kGrid: out["points"] = settings.points; break;
    case IndexRule::kSurrogate:
      out["cells"] = settings.cells;
      if (!every_cable) out["samples_per_cell"] = settings.samples;
      break;
  }
  return out;
}

}  // namespace cdpr::studies
