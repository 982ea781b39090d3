#pragma once
// `cdpr import caspr BODIES.xml CABLES.xml --out robot.json`: a robot of CASPR's model library
// as a cdpr robot file (core/robot/caspr_import.hpp).

#include <CLI/CLI.hpp>
#include <functional>
#include <ostream>

namespace cdpr::app {

/// Registers the subcommand; the returned action runs it after parsing (-1 when not chosen).
std::function<int(std::ostream& out)> add_import_command(CLI::App& app);

}  // namespace cdpr::app
