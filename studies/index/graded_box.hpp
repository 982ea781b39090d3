#pragma once
// A box whose points crowd towards its faces: the every-cable index's lattice points are in
// u in [0, 1]^3 and sit at x = min + (max - min) phi(u), axis by axis, with Sidi's sin^2
// transformation phi(u) = u - sin(2 pi u) / (2 pi), phi'(u) = 1 - cos(2 pi u).
//
// Why: where every cable is in the equilibrium, the faces of a workspace box are where one
// more cable goes slack, and there the pose error bends and the orientation error climbs
// steeply in a layer a few centimetres thick (CoGiRo: 52 to 116 mrad in the last 8.5 cm
// before a wall). Points uniform in x give such a layer the weight of a whole point spacing
// and overestimate the mean (by 3.1 mrad along one line of CoGiRo's RW_C with Simpson's
// rule at K = 6); phi' vanishes at the faces like u^2, so the layer is resolved by the
// crowded points and weighted by the volume it has. The mapped integrand f(x(u)) dx/du
// vanishes with its slope on the faces of [0, 1]^3: it is periodic, as a lattice rule needs
// (docs/performance.md "Every cable in the equilibrium").

#include "core/workspace/workspace.hpp"

namespace cdpr::studies {

class GradedBox {
 public:
  explicit GradedBox(const core::AxisBox& box) : box_(box) {}

  /// The point of the box at coordinates u in [0, 1]^3.
  core::Vec3 position(const core::Vec3& u) const;
  /// dx/du's determinant at u, m^3: prod (max - min)_a phi'(u_a).
  double jacobian(const core::Vec3& u) const;

 private:
  core::AxisBox box_;
};

}  // namespace cdpr::studies
