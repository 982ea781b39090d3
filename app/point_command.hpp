#pragma once
// `cdpr point`: DEGM_E at one desired pose.

#include <CLI/CLI.hpp>
#include <functional>
#include <ostream>

namespace cdpr::app {

/// Registers the subcommand; the returned action runs it after parsing.
std::function<int(std::ostream& out)> add_point_command(CLI::App& app);

}  // namespace cdpr::app
