#pragma once
// `cdpr study path|plane|volume|section3`: the paper's §3 studies.

#include <CLI/CLI.hpp>
#include <functional>
#include <ostream>

namespace cdpr::cli {

std::function<int(std::ostream& out)> add_study_command(CLI::App& app);

}  // namespace cdpr::cli
