#include "app/batch_bench.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <cmath>
#include <memory>
#include <random>

#include "app/bench_clock.hpp"
#include "studies/index/cell_sums.hpp"

namespace cdpr::app {

namespace {

struct BatchBenchFlags {
  int samples = 1024;  ///< the surrogate rule's default per cell
  int sets = 64;       ///< interpolant sets (one a cell's set)
  double min_seconds = 0.5;
};

// Seeded interpolants of the size of a cell's error and tensions (m, N).
std::vector<studies::Interpolants> random_sets(int count) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> error(0.0, 0.3), tension(-100.0, 3000.0);
  std::vector<studies::Interpolants> sets(static_cast<std::size_t>(count));
  for (studies::Interpolants& s : sets) {
    for (Eigen::Index i = 0; i < 27; ++i) {
      s(i, 0) = error(rng);
      for (Eigen::Index k = 1; k < 4; ++k) s(i, k) = tension(rng);
    }
  }
  return sets;
}

// Nanoseconds per (sample, set) of `kernel`, repeated for at least `seconds`; `sink` keeps the sums.
template <typename Kernel>
double ns_per_sample(const studies::CellSamples& samples, const std::vector<studies::Interpolants>& sets,
                     double seconds, double* sink, Kernel kernel) {
  return ns_per_item(seconds, [&] {
    for (const studies::Interpolants& s : sets) {
      for (const std::array<double, 27>& b : samples.basis) *sink += kernel(b, s).sum();
    }
    return sets.size() * samples.basis.size();
  });
}

Eigen::Vector4d one_at_a_time(const std::array<double, 27>& b, const studies::Interpolants& s) {
  Eigen::Vector4d out;
  for (int k = 0; k < 4; ++k) {
    std::array<double, 27> column;
    for (int i = 0; i < 27; ++i) column[static_cast<std::size_t>(i)] = s(i, k);
    out[k] = studies::interpolate(b, column);
  }
  return out;
}

int run_batch_bench(const BatchBenchFlags& flags, std::ostream& out) {
  const studies::CellSamples samples(flags.samples);
  const std::vector<studies::Interpolants> sets = random_sets(flags.sets);
  double sink = 0.0, gap = 0.0;
  for (const studies::Interpolants& s : sets) {
    for (const std::array<double, 27>& b : samples.basis) {
      gap = std::max(gap, (studies::interpolate4(b, s) - one_at_a_time(b, s)).cwiseAbs().maxCoeff());
    }
  }
  const double scalar = ns_per_sample(samples, sets, flags.min_seconds, &sink, one_at_a_time);
  const double batch = ns_per_sample(samples, sets, flags.min_seconds, &sink,
                                     [](const std::array<double, 27>& b, const studies::Interpolants& s) {
                                       return studies::interpolate4(b, s);
                                     });
  fmt::print(out, "surrogate sampling kernel, {} samples x {} sets, 1 thread:\n", flags.samples, flags.sets);
  fmt::print(out, "  one interpolant at a time  {:7.2f} ns per sample\n", scalar);
  fmt::print(out, "  the four at once (Eigen)   {:7.2f} ns per sample = {:.2f} x faster\n", batch, scalar / batch);
  fmt::print(out, "  largest difference {:.1e} (N or m; rounding)  checksum {:.6g}\n", gap, sink);
  return 0;
}

}  // namespace

std::function<int(std::ostream& out)> add_batch_bench(CLI::App& bench) {
  auto flags = std::make_shared<BatchBenchFlags>();
  CLI::App* cmd = bench.add_subcommand("batch",
                                       "the surrogate index's sampling kernel one interpolant at a time and four at once "
                                       "(Eigen's vectorised product), in one run");
  cmd->add_option("--samples", flags->samples, "quasi-random points per cell (default 1024)")->check(CLI::Range(1, 65536));
  cmd->add_option("--min-seconds", flags->min_seconds, "time per measurement, s (default 0.5)")->check(CLI::Range(0.01, 60.0));
  return [cmd, flags](std::ostream& out) { return cmd->parsed() ? run_batch_bench(*flags, out) : -1; };
}

}  // namespace cdpr::app
