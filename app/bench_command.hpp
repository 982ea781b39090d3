#pragma once
// `cdpr bench solver`: cost of one IGM_E evaluation and of one DEGM_E solve with each
// solver, measured in one run, with their ratios. A benchmark, never a test.

#include <CLI/CLI.hpp>
#include <functional>
#include <ostream>

namespace cdpr::app {

std::function<int(std::ostream& out)> add_bench_command(CLI::App& app);

}  // namespace cdpr::app
