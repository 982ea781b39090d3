#pragma once
// `cdpr bench calibration`: the time of a fit (item 5's 20 parameters from N measurements of a
// perturbed CDPR4) and of a designed campaign (K poses from N candidates), on one core.

#include <CLI/CLI.hpp>
#include <functional>
#include <ostream>

namespace cdpr::app {

/// Adds `calibration` under `bench`; the callback runs it when chosen (-1 otherwise).
std::function<int(std::ostream& out)> add_calibration_bench(CLI::App& bench);

}  // namespace cdpr::app
