#pragma once
// `cdpr compensate`: the lengths a controller commands so that the extended model puts the
// platform at the desired pose (core/compensation/three_cable_compensation.hpp, docs/compensation.md).

#include <CLI/CLI.hpp>
#include <functional>
#include <ostream>

namespace cdpr::app {

/// Registers the subcommand; the returned action runs it after parsing.
std::function<int(std::ostream& out)> add_compensate_command(CLI::App& app);

}  // namespace cdpr::app
