#pragma once
// A suspended CDPR: a point-mass platform (MODEL.md §1) or a rigid one (§9), its pulleys,
// winches and cables. SI units throughout.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "core/cable/cable_law.hpp"
#include "core/cable/cable_mount.hpp"
#include "core/cable/pulley.hpp"
#include "core/math/scalar.hpp"

namespace cdpr::core {

/// Cable properties (Table 1).
struct CableSpec {
  double young_modulus = 102.2e9;  ///< E, Pa
  double diameter = 0.004;         ///< d_c, m
  double max_tension = 5140.0;     ///< T_a, N
  /// t_min, N: the least tension the robot's winches hold (CASPR's force_min); the model's
  /// lower bound is the larger of it and --min-tension (core/model/tension_limits.hpp).
  double min_tension = 0.0;
  /// Mass per metre of unstretched cable, kg/m (Irvine's; 0: weightless, the paper's). Read
  /// by the catenary model only (--cable-model catenary).
  double linear_mass = 0.0;
  /// The cable law's quadratic and cubic moduli, Pa (MODEL.md §10: t = S (E ε + E2 ε² + E3 ε³),
  /// core/cable/cable_law.hpp); both 0: the linear law, the paper's.
  double law_e2 = 0.0;
  double law_e3 = 0.0;
  /// Whether the cable law has a term beyond the linear one (E2 or E3 not 0).
  bool polynomial_law() const { return law_e2 != 0.0 || law_e3 != 0.0; }
  /// Cross-section S = pi d_c^2 / 4, m^2.
  double area() const;
  /// Axial stiffness E S, N.
  double axial_stiffness() const { return young_modulus * area(); }
};

/// Constant description of a robot, shared read-only by every thread.
struct Robot {
  std::string name;
  std::vector<Vec3> pulleys;  ///< A_i: swivel points, the standard model's exit points
  std::vector<Vec3> winches;  ///< C_i: winch exit points, on the swivel axis behind A_i (C_i = A_i - l_i a_i)
  /// a_i: each pulley's unit swivel axis (MODEL.md §11); empty: +z for every pulley, the paper's.
  std::vector<Vec3> pulley_axes;
  double platform_mass = 300.0;  ///< M, kg
  double gravity = 9.81;         ///< g, m/s^2
  CableSpec cable;
  /// Young's modulus of each cable, Pa, when they differ; empty: cable.young_modulus for all.
  std::vector<double> cable_young_modulus;
  PulleyDesign pulley;  ///< every cable's pulley, unless cable_pulleys gives each its own
  /// Each cable's own pulley design when they differ; empty: `pulley` for all.
  std::vector<PulleyDesign> cable_pulleys;
  /// Floor of the workspace, m; none: the lowest winch. Set when the winches' exit points
  /// are above the floor (a shorter dead length) and the platform still reaches the floor.
  std::optional<double> floor;
  /// Top of the workspace, m; none: the lowest pulley (a suspended robot hangs below every
  /// pulley). Set for fully constrained robots, whose pulleys stand below the platform too.
  std::optional<double> ceiling;
  /// Rigid platform (MODEL.md §9): b_i, where cable i is attached, in the platform frame
  /// (origin at the reference point P); empty: a point mass (every b_i = 0, §1).
  std::vector<Vec3> anchors;
  Vec3 center_of_mass = Vec3::Zero();  ///< c, G in the platform frame (rigid platforms), m
  /// Each cable's length offset, m: its encoder's zero, the unstretched length paid out being
  /// the commanded one plus the offset (calibration); empty: 0 for every cable.
  std::vector<double> cable_length_offset;
  /// Where each value of an imported robot came from (field, source), written to the robot
  /// file as "sources" for the reader to check; empty for presets and hand-written files.
  std::vector<std::pair<std::string, std::string>> sources;

  int cable_count() const { return static_cast<int>(pulleys.size()); }
  /// a_i of cable i (0-based): +z unless pulley_axes gives it.
  Vec3 axis(int i) const { return pulley_axes.empty() ? Vec3::UnitZ() : pulley_axes[static_cast<std::size_t>(i)]; }
  /// Cable i's mount on the frame: A_i, C_i and a_i (0-based).
  CableMount mount(int i) const {
    const auto k = static_cast<std::size_t>(i);
    return pulley_axes.empty() ? CableMount::on_axis(pulleys[k], winches[k], Vec3::UnitZ())
                               : CableMount::on_axis(pulleys[k], winches[k], pulley_axes[k]);
  }
  /// Every cable's mount, in cable order.
  std::vector<CableMount> mounts() const {
    std::vector<CableMount> out;
    for (int i = 0; i < cable_count(); ++i) out.push_back(mount(i));
    return out;
  }
  /// True when every pulley swivels about +z (the paper's robots, every preset).
  bool vertical_axes() const {
    for (int i = 0; i < cable_count(); ++i) {
      if (!mount(i).vertical) return false;
    }
    return true;
  }
  /// True for a rigid platform with six degrees of freedom.
  bool rigid_platform() const { return !anchors.empty(); }
  /// The pulley design of cable i (0-based).
  const PulleyDesign& pulley_of(int i) const {
    return cable_pulleys.empty() ? pulley : cable_pulleys[static_cast<std::size_t>(i)];
  }
  /// b_i of cable i (0-based), m: zero for a point mass.
  Vec3 anchor(int i) const { return anchors.empty() ? Vec3::Zero() : anchors[static_cast<std::size_t>(i)]; }
  /// E of cable i (0-based), Pa.
  double young_modulus(int i) const {
    return cable_young_modulus.empty() ? cable.young_modulus : cable_young_modulus[static_cast<std::size_t>(i)];
  }
  /// Length offset of cable i (0-based), m: unstretched = commanded + offset.
  double length_offset(int i) const {
    return cable_length_offset.empty() ? 0.0 : cable_length_offset[static_cast<std::size_t>(i)];
  }
  /// Axial stiffness E S of cable i, N.
  double axial_stiffness(int i) const { return young_modulus(i) * cable.area(); }
  /// The law of cable i (0-based, MODEL.md §10): E1 its Young's modulus, E2 and E3 the
  /// robot's (cable.law_e2, cable.law_e3). `elastic` false: an inextensible cable, ε(t) = 0.
  CableLaw cable_law(int i, bool elastic = true) const;
  /// The cable's weight per metre of unstretched length, w = linear mass x g, N/m.
  double cable_weight_per_length() const { return cable.linear_mass * gravity; }
  /// External wrench on the point mass, w_ext = (0, 0, -M g), N.
  Vec3 external_force() const { return Vec3(0.0, 0.0, -platform_mass * gravity); }
};

/// Every cable's number, 0-based, 0..m-1.
inline std::vector<int> cable_indices(const Robot& robot) {
  std::vector<int> cables;
  for (int i = 0; i < robot.cable_count(); ++i) cables.push_back(i);
  return cables;
}

/// True for a suspended robot of the paper's kind: every pulley swivels about +z and the
/// workspace ends at the lowest pulley (no ceiling given), so the platform hangs below every
/// pulley and each vertical column of the frame meets the feasible region in one run. A fully
/// constrained robot (a ceiling, pulleys below the platform) or a tilted axis is not.
inline bool hangs_below_pulleys(const Robot& robot) { return !robot.ceiling && robot.vertical_axes(); }

/// True when some cable's pulley has the exact-equilibrium option (a DR pulley).
inline bool has_exact_equilibrium(const Robot& robot) {
  for (int i = 0; i < robot.cable_count(); ++i) {
    if (has_exact_equilibrium(robot.pulley_of(i).joint)) return true;
  }
  return false;
}

/// Checks every field: at least 3 cables, finite coordinates, each axis a unit vector and C_i
/// on it strictly behind A_i, no two pulleys at one point, M > 0, g > 0, E > 0, d_c > 0, T_a > 0, and for sr/dr r_p > 0 and h >= r_p
/// (for none, h = r_p = 0 is enforced by the caller's choice of joint), for every cable's
/// pulley; a floor, when set, finite and below the ceiling (the lowest pulley, or the robot's
/// ceiling, itself at most the highest pulley); a rigid platform's anchors one
/// per cable and finite, its centre of mass within 10 m of P.
/// @throws std::invalid_argument naming the field, its value and the limit.
void validate(const Robot& robot);

/// "linear" or "polynomial E2 = ... Pa, E3 = ... Pa", for reports.
std::string describe_cable_law(const Robot& robot);

/// The paper's robots (MODEL.md §1, Table 1), "cdpr3" or "cdpr4", and "cogiro", LIRMM's
/// CoGiRo prototype with a rigid platform (core/robot/presets.cpp says which values are the
/// prototype's and which are assumptions).
/// @throws std::invalid_argument for an unknown name.
Robot preset_robot(const std::string& name);

/// The names preset_robot knows.
const std::vector<std::string>& preset_names();

/// Reference envelope volume V_T of the presets (MODEL.md §1), m^3; for a custom robot the
/// volume of its frame (pulleys' top-view convex hull times the height), computed.
double envelope_volume(const Robot& robot);

/// Throws unless p is finite and inside the frame: top view inside the convex hull of the
/// pulleys, height between the lowest winch and the lowest pulley.
/// @throws std::invalid_argument naming the coordinate and the limit.
void require_inside_frame(const Robot& robot, const Vec3& p);

/// True when p is finite and inside the frame (see require_inside_frame). For many points,
/// build a Frame (core/robot/frame.hpp) once instead.
bool inside_frame(const Robot& robot, const Vec3& p);

}  // namespace cdpr::core
