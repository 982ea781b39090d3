#pragma once
// `cdpr calibrate`: measurement campaigns (docs/calibration.md). `simulate` writes the
// measurement file a "true" robot gives; fitting and designing campaigns are to come.

#include <CLI/CLI.hpp>
#include <functional>
#include <ostream>

namespace cdpr::app {

/// Registers `calibrate` and its subcommands; the function runs the one given (-1 if none).
std::function<int(std::ostream& out)> add_calibrate_command(CLI::App& app);

}  // namespace cdpr::app
