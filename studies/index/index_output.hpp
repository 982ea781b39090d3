#pragma once
// The global index in summary.json: its value, rule, estimated error and cost.

#include <nlohmann/json.hpp>

#include "studies/index/global_index.hpp"

namespace cdpr::studies {

/// Adds index, index_rule, index_error, index_solves, index_set_solves, averaged_points
/// (feasible nodes), feasible_fraction and statuses (of the nodes) to `out`.
void add_index_json(const GlobalIndex& index, nlohmann::json* out);

/// {"rule", "points"} or {"rule", "cells", "nodes", "samples_per_cell"}, with "description";
/// `every_cable`: the equilibrium holds every cable, the surrogate rule is a lattice rule of
/// (2K+1)^3 - 1 points ("nodes"), no points per cell.
nlohmann::json index_settings_json(const IndexSettings& settings, bool every_cable = false);

}  // namespace cdpr::studies
