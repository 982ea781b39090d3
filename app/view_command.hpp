#pragma once
// `cdpr view --robot R [--at X,Y,Z] [--rpy ...] [--study DIR] --out view.html`: the robot and a
// study's errors in 3-D, one self-contained page (docs/view.md).

#include <CLI/CLI.hpp>
#include <functional>
#include <ostream>

namespace cdpr::app {

/// Registers the subcommand; the returned action runs it after parsing (-1 when not chosen).
std::function<int(std::ostream& out)> add_view_command(CLI::App& app);

}  // namespace cdpr::app
