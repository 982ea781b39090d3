#pragma once
// `cdpr bench volume`: the §3 volumes by counting every cell and by the adaptive rule, on the
// paper's four robots at one cell size: cells solved, seconds, R_V at the limits, the largest
// gap on the R_V curve and the rule's own estimates; one run, every core.

#include <CLI/CLI.hpp>
#include <functional>
#include <ostream>

namespace cdpr::app {

/// Adds `volume` under `bench`; the callback runs it when chosen (-1 otherwise).
std::function<int(std::ostream& out)> add_volume_bench(CLI::App& bench);

}  // namespace cdpr::app
