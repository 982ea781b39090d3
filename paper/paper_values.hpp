#pragma once
// The paper's values, in one table (MODEL.md §7 "What the paper reports", and the paper's
// sections it cites). They are for comparison, never for tuning: nothing in core/ or
// studies/ reads them.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/cable/pulley.hpp"
#include "core/robot/robot.hpp"

namespace cdpr::paper {

/// Fig. 12 at z = 2.5 m: error at the centre and at the far end of the range, m.
struct PlaneRange {
  double centre;   ///< SR: the minimum (at the centre); CDPR4_DR: the maximum (at the centre)
  double extreme;  ///< SR: the maximum (towards the corners); CDPR4_DR: the minimum (corners)
  bool extreme_is_maximum;  ///< which of the two `extreme` is
};

/// An optimal pulley of Table 3 and its line of Fig. 17 (h = slope r_p).
struct Optimum {
  double slope, h, r_p, index;  ///< -, m, m, m
  const char* line_source;      ///< "eq. (17)" or "eq. (18)"
};

/// Fig. 18 and §5.2 for an optimal pulley: index at the nominal E, band below and above,
/// and where the E_min and E_max curves cross along the Fig. 19 path.
struct YoungBand {
  double nominal, minus, plus, crossing;  ///< m, m, m, m along the path
  double relative_width() const { return (minus + plus) / nominal; }
};

/// Everything the paper reports that we compare with.
struct PaperTable {
  double plane_z = 2.5;             ///< m, Fig. 12
  /// Table 2: the levels of the plan's factors (the field of study of §4.3), m.
  double h_low = 0.100, h_high = 0.150, r_p_low = 0.035, r_p_high = 0.098;
  double rw_c_volume = 80.31;       ///< m^3, §4.2.1
  int smallest_rw_max_test = 6;     ///< §4.2.1
  double test_1_index = 0.05;       ///< m, Fig. 15 (about)
  double test_7_index = 0.29;       ///< m, Fig. 15 (about)
  double e_min = 67.2e9, e_nominal = 102.2e9, e_max = 137.2e9;  ///< Pa, §5.1
  std::vector<double> fig13_limits{0.05, 0.15};  ///< m, the error limits of Fig. 13
  core::Vec3 young_path_from{-2.32, 0.0, 0.0}, young_path_to{2.32, 0.0, 3.75};  ///< §5.2

  /// §3.3: the path of a preset, or nothing for another robot.
  std::optional<std::pair<core::Vec3, core::Vec3>> path(const std::string& robot) const;
  /// §3.3.1: the length of that path, m (6.61 for CDPR3, 7.07 for CDPR4).
  std::optional<double> path_length(const std::string& robot) const;
  /// Fig. 12 (CDPR3_DR: "minimum in an intermediate area", no number).
  std::optional<PlaneRange> fig12(const std::string& robot, core::Joint joint) const;
  /// Fig. 13: R_V for a limit of 0.05 or 0.15 m; SR at 0.05 m is 0 (no V_L).
  std::optional<double> fig13_rv(const std::string& robot, core::Joint joint, double limit) const;
  /// Table 3 and eqs. (17)-(18).
  std::optional<Optimum> optimum(core::Joint joint) const;
  /// Fig. 18 and §5.2.
  std::optional<YoungBand> young_band(core::Joint joint) const;
  /// Table 3's pulley of a joint (SR*, DR*). @throws std::invalid_argument for another joint.
  core::PulleyDesign optimal_pulley(core::Joint joint) const;
};

/// True when (r_p, h) lies in the plan's field: the Table 2 levels with h >= r_p (§4.3).
bool in_study_field(double r_p, double h);

/// The table.
const PaperTable& table();

}  // namespace cdpr::paper
