#pragma once
// The `cdpr` command line, callable in-process (the tests drive it like a user).

#include <ostream>
#include <string>
#include <vector>

namespace cdpr::app {

/// Runs `cdpr args...` (args excludes the program name). Returns the exit code: 0 on
/// success, 1 for bad input (message on err), CLI11's code for a bad command line.
int run_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// Lets options take negative numbers as users type them: `--at -1.2,0.5,2` becomes
/// `--at=-1.2,0.5,2` (CLI11 would read "-1.2,..." as a short flag).
std::vector<std::string> join_negative_values(const std::vector<std::string>& args);

}  // namespace cdpr::app
