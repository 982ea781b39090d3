#pragma once
// `cdpr bench batch`: the surrogate index's sampling kernel, the error and three tensions of a
// set interpolated at a quasi-random point of a cell, one interpolant at a time (interpolate)
// and the four at once (interpolate4, Eigen's vectorised product); one run, one thread, and
// the largest difference between the two.

#include <CLI/CLI.hpp>
#include <functional>
#include <ostream>

namespace cdpr::app {

/// Adds `batch` under `bench`; the callback runs it when chosen (-1 otherwise).
std::function<int(std::ostream& out)> add_batch_bench(CLI::App& bench);

}  // namespace cdpr::app
