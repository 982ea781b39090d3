#include "paper/paper_values.hpp"

#include <cmath>
#include <stdexcept>

namespace cdpr::paper {

namespace {

bool is_limit(double limit, double value) { return std::abs(limit - value) < 1e-12; }

}  // namespace

std::optional<std::pair<core::Vec3, core::Vec3>> PaperTable::path(const std::string& robot) const {
  if (robot == "cdpr3") return std::make_pair(core::Vec3(-2.5, -1.44, 0), core::Vec3(1.25, 0.72, 5));
  if (robot == "cdpr4") return std::make_pair(core::Vec3(-2.5, 0, 0), core::Vec3(2.5, 0, 5));
  return std::nullopt;
}

std::optional<double> PaperTable::path_length(const std::string& robot) const {
  if (robot == "cdpr3") return 6.61;
  if (robot == "cdpr4") return 7.07;
  return std::nullopt;
}

std::optional<PlaneRange> PaperTable::fig12(const std::string& robot, core::Joint joint) const {
  switch (joint) {
    case core::Joint::kNone: return std::nullopt;
    case core::Joint::kSR:
      if (robot == "cdpr3") return PlaneRange{0.13, 0.21, true};
      if (robot == "cdpr4") return PlaneRange{0.09, 0.19, true};
      return std::nullopt;
    case core::Joint::kDR:
      if (robot == "cdpr4") return PlaneRange{0.08, 0.035, false};
      return std::nullopt;
  }
  core::unknown_joint(joint);
}

std::optional<double> PaperTable::fig13_rv(const std::string& robot, core::Joint joint, double limit) const {
  const bool cdpr3 = robot == "cdpr3", cdpr4 = robot == "cdpr4";
  if (!cdpr3 && !cdpr4) return std::nullopt;
  switch (joint) {
    case core::Joint::kNone: return std::nullopt;
    case core::Joint::kSR:
      if (is_limit(limit, 0.05)) return 0.0;
      if (is_limit(limit, 0.15)) return cdpr3 ? 0.54 : 0.72;
      return std::nullopt;
    case core::Joint::kDR:
      if (is_limit(limit, 0.05)) return cdpr3 ? 0.59 : 0.45;
      if (is_limit(limit, 0.15)) return cdpr3 ? 0.75 : 0.79;
      return std::nullopt;
  }
  core::unknown_joint(joint);
}

std::optional<Optimum> PaperTable::optimum(core::Joint joint) const {
  switch (joint) {
    case core::Joint::kNone: return std::nullopt;
    case core::Joint::kSR: return Optimum{40.0 / 13.0, 0.1077, 0.035, 0.05375, "eq. (17)"};
    case core::Joint::kDR: return Optimum{5.0 / 4.0, 0.100, 0.080, 0.02328, "eq. (18)"};
  }
  core::unknown_joint(joint);
}

std::optional<YoungBand> PaperTable::young_band(core::Joint joint) const {
  switch (joint) {
    case core::Joint::kNone: return std::nullopt;
    case core::Joint::kSR: return YoungBand{0.05375, 0.00029, 0.0015, 1.55};
    case core::Joint::kDR: return YoungBand{0.02328, 0.0012, 0.0039, 1.23};
  }
  core::unknown_joint(joint);
}

bool in_study_field(double r_p, double h) {
  constexpr double kTolerance = 1e-12;
  const PaperTable& t = table();
  return h >= t.h_low - kTolerance && h <= t.h_high + kTolerance && r_p >= t.r_p_low - kTolerance &&
         r_p <= t.r_p_high + kTolerance && h >= r_p - kTolerance;
}

core::PulleyDesign PaperTable::optimal_pulley(core::Joint joint) const {
  const auto best = optimum(joint);
  if (!best) throw std::invalid_argument("the paper has no optimal pulley for joint " + core::to_string(joint));
  return {joint, best->h, best->r_p};
}

const PaperTable& table() {
  static const PaperTable instance;
  return instance;
}

}  // namespace cdpr::paper
