#pragma once
// `cdpr analyze PLAN.toml --responses FILE.csv`: a designed experiment whose responses were
// measured (on a real robot, in a lab), analysed as `cdpr run` analyses its own.

#include <CLI/CLI.hpp>
#include <functional>
#include <ostream>

namespace cdpr::app {

std::function<int(std::ostream& out)> add_analyze_command(CLI::App& app);

}  // namespace cdpr::app
