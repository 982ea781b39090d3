#include "app/volume_bench.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <chrono>
#include <cmath>
#include <memory>

#include "studies/volume/volume_study.hpp"

namespace cdpr::app {

namespace {

struct VolumeBenchFlags {
  double cell = 0.05;
  int robots = 4;
  int threads = 0;
};

struct Timed {
  studies::VolumeSummary summary;
  double seconds = 0.0;
};

Timed timed_volume(const studies::StudyContext& ctx, const studies::VolumeSettings& settings) {
  const auto start = std::chrono::steady_clock::now();
  Timed t;
  t.summary = studies::compute_volume(ctx, settings).summary;
  t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return t;
}

void print_pair(std::ostream& out, const std::string& name, const Timed& count, const Timed& adaptive) {
  const studies::VolumeSummary &c = count.summary, &a = adaptive.summary;
  fmt::print(out, "{}: {} cells; count {:.2f} s, adaptive {:.2f} s = {:.2f} x faster, {} cells solved ({:.1f} %)\n", name,
             c.counts.total(), count.seconds, adaptive.seconds, count.seconds / adaptive.seconds, a.rule.solved,
             100.0 * static_cast<double>(a.rule.solved) / static_cast<double>(c.counts.total()));
  for (std::size_t i = 0; i < c.limits.size(); ++i) {
    const double gap = a.limits[i].R_V - c.limits[i].R_V;
    fmt::print(out, "  R_V({:g}): count {:.6f}, adaptive {:.6f}, gap {:+.2e} ({:+.3f} % of R_V), estimate {:.2e}\n",
               c.limits[i].limit, c.limits[i].R_V, a.limits[i].R_V, gap, 100.0 * gap / c.limits[i].R_V,
               a.rule.check->volume_error(i, a.cell.prod()).value_or(NAN) / a.V_T);
  }
  double curve_gap = 0.0;
  for (std::size_t i = 0; i < c.curve.size(); ++i) curve_gap = std::max(curve_gap, std::abs(a.curve[i].second - c.curve[i].second));
  const studies::AdaptiveCheck& check = *a.rule.check;
  double estimate = 0.0;
  for (std::size_t i = a.limits.size(); i < check.misplaced.size(); ++i) {
    estimate = std::max(estimate, check.volume_error(i, a.cell.prod()).value_or(NAN) / a.V_T);
  }
  fmt::print(out, "  R_V curve: largest gap {:.2e} of V_T, estimate {:.2e}; feasible volume {:.3f} vs {:.3f} m^3\n",
             curve_gap, estimate, c.feasible_volume, a.feasible_volume);
}

int run_volume_bench(const VolumeBenchFlags& flags, std::ostream& out) {
  int done = 0;
  fmt::print(out, "the §3 volumes at {:g} m cells, limits 0.05 and 0.15 m, no convergence check, nothing written\n",
             flags.cell);
  for (const char* preset : {"cdpr3", "cdpr4"}) {
    for (core::Joint joint : {core::Joint::kSR, core::Joint::kDR}) {
      if (done++ == flags.robots) return 0;
      studies::ContextSettings s;
      s.robot = core::preset_robot(preset);
      s.robot.pulley = {joint, 0.1, 0.0665};
      s.options.model.strict = true;  // the paper study's convention
      s.threads = flags.threads;
      const studies::StudyContext ctx = studies::make_context(s);
      studies::VolumeSettings settings;
      settings.limits = {0.05, 0.15};
      settings.spacing = flags.cell;
      settings.convergence_check = false;
      settings.write_csv = false;
      settings.rule = studies::VolumeRule::kCount;
      const Timed count = timed_volume(ctx, settings);
      settings.rule = studies::VolumeRule::kAdaptive;
      print_pair(out, ctx.configuration(), count, timed_volume(ctx, settings));
    }
  }
  return 0;
}

}  // namespace

std::function<int(std::ostream& out)> add_volume_bench(CLI::App& bench) {
  auto flags = std::make_shared<VolumeBenchFlags>();
  CLI::App* cmd = bench.add_subcommand("volume",
                                       "the §3 volumes by counting every cell and by the adaptive rule on the paper's "
                                       "four robots: cells solved, times, R_V and its gaps, in one run");
  cmd->add_option("--cell", flags->cell, "cell side, m (default 0.05, the paper study's)")->check(CLI::Range(0.02, 1.0));
  cmd->add_option("--robots", flags->robots, "how many of CDPR3 SR, DR, CDPR4 SR, DR (default 4)")->check(CLI::Range(1, 4));
  cmd->add_option("--threads", flags->threads, "worker threads (0: all cores)")->check(CLI::Range(0, 256));
  return [cmd, flags](std::ostream& out) { return cmd->parsed() ? run_volume_bench(*flags, out) : -1; };
}

}  // namespace cdpr::app
