#pragma once
// `cdpr study NAME` (and top-level studies such as `cdpr check`): one subcommand per
// registered study, with the model flags, the engine flags and the study's own options.

#include <CLI/CLI.hpp>
#include <functional>
#include <ostream>

namespace cdpr::app {

/// Adds every registered study to `app`. The returned callback runs the study whose command
/// was given and returns its exit code, or -1 when none was.
std::function<int(std::ostream& out)> add_study_commands(CLI::App& app);

}  // namespace cdpr::app
