#pragma once
// `cdpr bench robots`: a fully constrained robot's solve (IPAnema 2 from CASPR, eight cables,
// the pretensioned controller) against a suspended one of the same cable count (the CoGiRo
// preset, the standard controller), both with the paper's SR pulleys, and the time of a CASPR
// import; one run, one core, ratios measured together.

#include <CLI/CLI.hpp>
#include <functional>
#include <ostream>

namespace cdpr::app {

/// Adds `robots` under `bench`; the callback runs it when chosen (-1 otherwise).
std::function<int(std::ostream& out)> add_robots_bench(CLI::App& bench);

}  // namespace cdpr::app
