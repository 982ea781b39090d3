#pragma once
// Cable laws (MODEL.md §10): how a cable's tension follows its strain ε = (L_TE - L0) / L0,
// for every solver of straight cables. One law covers both of MODEL.md's:
//   t = S (E1 ε + E2 ε² + E3 ε³),  E1 the cable's Young's modulus, E2 and E3 the robot's,
// the linear law (the paper's) where E2 = E3 = 0, computed then by the very expressions of
// t = E S ε, so that its results are the linear law's bit for bit. A cable with ε <= 0 is
// slack (the every-cable and rigid solvers' rule); the three-cable model, whose statics may
// ask a cable to push, extends the law below ε = 0 by its tangent there, t = E1 S ε.

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "core/math/scalar.hpp"

namespace cdpr::core {

/// One cable's law at its unstretched length L0, in its stretch s = L_TE - L0 (m): what the
/// every-cable and rigid solvers evaluate where s > 0. Templated on the scalar for Jets.
struct StretchLaw {
  double stiffness = 0.0;  ///< E1 S / L0, N/m: the linear term
  double quadratic = 0.0;  ///< E2 S / L0², N/m²
  double cubic = 0.0;      ///< E3 S / L0³, N/m³

  /// Whether the law has a term beyond the linear one.
  bool stiffens() const { return quadratic != 0.0 || cubic != 0.0; }

  /// t(s), N.
  template <typename T>
  T tension(const T& s) const {
    if (!stiffens()) return T(stiffness) * s;
    return s * secant(s);
  }
  /// t(s) / s, N/m: the linear law's stiffness.
  template <typename T>
  T secant(const T& s) const {
    if (!stiffens()) return T(stiffness);
    return T(stiffness) + s * (T(quadratic) + T(cubic) * s);
  }
  /// dt/ds - t/s, N/m: 0 for the linear law (see pull_jacobian).
  double tangent_excess(double s) const { return s * (quadratic + 2.0 * cubic * s); }
  /// d(t u)/dP of a taut cable pulling along u, whose path grows by grad_L and whose direction
  /// turns by du per metre of P: t' u grad_L + t du, written secant (u grad_L + s du) +
  /// excess (u grad_L), so that the linear law's is k (u grad_L + s du) to the bit.
  Eigen::Matrix3d pull_jacobian(double s, const Eigen::Vector3d& u, const Eigen::RowVector3d& grad_L,
                                const Eigen::Matrix3d& du) const {
    const Eigen::Matrix3d u_grad_L = u * grad_L;
    return secant(s) * (u_grad_L + s * du) + tangent_excess(s) * u_grad_L;
  }
  /// dt/ds, N/m.
  double tangent(double s) const { return stiffness + s * (2.0 * quadratic + 3.0 * cubic * s); }
  /// The law with every modulus times `factor` (a softer cable, for continuation).
  StretchLaw scaled(double factor) const { return {stiffness * factor, quadratic * factor, cubic * factor}; }
  /// The energy stored, ∫ t ds from 0 to s, J (MODEL.md §10: S L0 (E1 ε²/2 + E2 ε³/3 + E3 ε⁴/4)).
  template <typename T>
  T energy(const T& s) const {
    if (!stiffens()) return T(0.5 * stiffness) * s * s;
    return s * s * (T(0.5 * stiffness) + s * (T(quadratic / 3.0) + T(0.25 * cubic) * s));
  }
};

/// The largest initial stiffness among `laws`, N/m.
inline double stiffest_cable(const std::vector<StretchLaw>& laws) {
  double largest = laws.front().stiffness;
  for (const StretchLaw& law : laws) largest = std::max(largest, law.stiffness);
  return largest;
}

/// One cable's law in its strain: what the three-cable model and the compensations evaluate
/// (the length a tension stretches a cable to, L0 (1 + ε(t))).
class CableLaw {
 public:
  /// An inextensible cable: ε(t) = 0.
  CableLaw() = default;
  /// t = E1S ε + E2S ε² + E3S ε³ (each modulus times the cross-section S, N): a robot's
  /// cable is Robot::cable_law. @pre E1S > 0.
  CableLaw(double E1S, double E2S, double E3S) : axial_(E1S), compliance_(1.0 / E1S), e2s_(E2S), e3s_(E3S) {}

  bool stiffens() const { return e2s_ != 0.0 || e3s_ != 0.0; }
  /// t(ε), N (the tangent extension below ε = 0).
  double tension(double strain) const;
  /// dt/dε, N.
  double tangent(double strain) const;
  /// ε(t), the law's inverse (unique: the law is increasing, validate() checks it up to T_a;
  /// NaN above the largest tension of a law that turns down beyond T_a); a Jet tension gives ε's derivative through one Newton step at the converged ε.
  template <typename T>
  T strain(const T& tension) const {
    if (!stiffens()) return tension * compliance_;
    const double e = strain_of(value_of(tension));
    return T(e) + (tension - T(this->tension(e))) / this->tangent(e);
  }
  /// dε/dt, 1/N.
  double strain_slope(double tension) const {
    if (!stiffens()) return compliance_;
    return 1.0 / tangent(strain_of(tension));
  }
  /// 1 / (E1 S), 1/N (0 for an inextensible cable).
  double compliance() const { return compliance_; }
  /// The law at unstretched length L0, m.
  StretchLaw at_length(double L0) const { return {axial_ / L0, e2s_ / (L0 * L0), e3s_ / (L0 * L0 * L0)}; }

 private:
  /// NaN above the law's largest tension where it stops increasing (beyond T_a: validate()).
  double strain_of(double tension) const;

  double axial_ = 0.0;       ///< E1 S, N
  double compliance_ = 0.0;  ///< 1 / (E1 S), 1/N
  double e2s_ = 0.0;         ///< E2 S, N
  double e3s_ = 0.0;         ///< E3 S, N
};

/// The smallest strain > 0 where E1 + 2 E2 ε + 3 E3 ε² = 0, if any: where the law
/// t = S (E1 ε + E2 ε² + E3 ε³) stops increasing (MODEL.md §10 requires it beyond T_a).
std::optional<double> turning_strain(double E1, double E2, double E3);

}  // namespace cdpr::core
