#include "studies/index/index_settings.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace cdpr::studies {

IndexRule parse_index_rule(const std::string& text) {
  if (text == "fast") return IndexRule::kSurrogate;
  if (const std::optional<IndexRule> rule = kIndexRuleNames.find(text)) return *rule;
  throw std::invalid_argument(
      fmt::format("index rule \"{}\" is not one of grid, surrogate, fast (= surrogate)", text));
}

namespace {

int grid_nodes_per_axis(std::size_t points) {
  return static_cast<int>(std::ceil(std::cbrt(static_cast<double>(points)) - 1e-9));
}

}  // namespace

void validate(const IndexSettings& settings) {
  switch (settings.rule) {
    case IndexRule::kGrid:
      if (settings.points < kMinIndexPoints) {
        throw std::invalid_argument(
            fmt::format("--points = {} must be at least {} (2 per axis)", settings.points, kMinIndexPoints));
      }
      return;
    case IndexRule::kSurrogate:
      if (settings.cells < 2 || settings.cells % 2 != 0 || settings.cells > kMaxIndexCells) {
        throw std::invalid_argument(fmt::format(
            "--index-cells = {} must be even, from 2 to {} (the error estimate compares K with K/2 cells)",
            settings.cells, kMaxIndexCells));
      }
      if (settings.samples < 1 || settings.samples > kMaxIndexSamples) {
        throw std::invalid_argument(
            fmt::format("--index-samples = {} must be from 1 to {}", settings.samples, kMaxIndexSamples));
      }
      return;
  }
  throw std::logic_error("unknown index rule");
}

double index_nodes(const IndexSettings& settings) {
  switch (settings.rule) {
    case IndexRule::kGrid: return std::pow(grid_nodes_per_axis(settings.points), 3);
    case IndexRule::kSurrogate: return std::pow(2.0 * settings.cells + 1.0, 3);
  }
  throw std::logic_error("unknown index rule");
}

std::string index_key(const core::AxisBox& box, const IndexSettings& settings) {
  const std::string b = fmt::format("box {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}", box.min.x(), box.min.y(),
                                    box.min.z(), box.max.x(), box.max.y(), box.max.z());
  switch (settings.rule) {
    case IndexRule::kGrid: return fmt::format("{} points {}", b, settings.points);
    case IndexRule::kSurrogate:
      return fmt::format("{} surrogate cells {} samples {}", b, settings.cells, settings.samples);
  }
  throw std::logic_error("unknown index rule");
}

std::int64_t every_cable_lattice_points(int cells) {
  const std::int64_t side = 2 * static_cast<std::int64_t>(cells) + 1;
  return side * side * side - 1;
}

std::string describe(const IndexSettings& settings, bool every_cable) {
  if (!every_cable || settings.rule == IndexRule::kGrid) return describe(settings);
  return fmt::format("rank-1 lattice, K = {} ({} points)", settings.cells, every_cable_lattice_points(settings.cells));
}

long long index_points(const IndexSettings& settings, bool every_cable) {
  if (every_cable && settings.rule == IndexRule::kSurrogate) return every_cable_lattice_points(settings.cells);
  return static_cast<long long>(index_nodes(settings));
}

std::string describe(const IndexSettings& settings) {
  switch (settings.rule) {
    case IndexRule::kGrid: {
      const int n = grid_nodes_per_axis(settings.points);
      return fmt::format("grid, N = {} ({}^3)", n * n * n, n);
    }
    case IndexRule::kSurrogate:
      return fmt::format("surrogate, K = {} ({} nodes), {} points per cell", settings.cells,
                         static_cast<long long>(index_nodes(settings)), settings.samples);
  }
  throw std::logic_error("unknown index rule");
}

}  // namespace cdpr::studies
