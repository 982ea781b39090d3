#pragma once
// `cdpr run PLAN.toml`: a designed experiment from a plan file.

#include <CLI/CLI.hpp>
#include <functional>
#include <ostream>

namespace cdpr::app {

std::function<int(std::ostream& out)> add_run_command(CLI::App& app);

}  // namespace cdpr::app
