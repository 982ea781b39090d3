#pragma once
// A box whose lattice crowds towards its faces: the every-cable index's nodes are uniform in
// u in [0, 1]^3 and sit at x = min + (max - min) phi(u), axis by axis, with Sidi's sin^2
// transformation phi(u) = u - sin(2 pi u) / (2 pi), phi'(u) = 1 - cos(2 pi u).
//
// Why: where every cable is in the equilibrium, the faces of a workspace box are where one
// more cable goes slack, and there the pose error bends and the orientation error climbs
// steeply in a layer a few centimetres thick (CoGiRo: 52 to 116 mrad in the last 8.5 cm
// before a wall). A uniform lattice gives the node on such a face a weight far larger than
// the layer (with Simpson's rule at K = 6, a sixth of a cell: 0.40 m of CoGiRo's 14.25 m
// along x) and overestimates the mean (by 3.1 mrad along one line of CoGiRo's RW_C); phi'
// vanishes at the faces like u^2, so the layer is resolved by the crowded nodes and weighted
// by the volume it has (docs/performance.md "Every cable in the equilibrium").

#include "core/workspace.hpp"

namespace cdpr::studies {

class GradedBox {
 public:
  explicit GradedBox(const core::AxisBox& box) : box_(box) {}

  /// The point of the box at lattice coordinates u in [0, 1]^3.
  core::Vec3 position(const core::Vec3& u) const;
  /// dx/du's determinant at u, m^3: prod (max - min)_a phi'(u_a).
  double jacobian(const core::Vec3& u) const;
  /// The box that lattice coordinates `u` (a box in [0, 1]^3) span.
  core::AxisBox image(const core::AxisBox& u) const;

 private:
  core::AxisBox box_;
};

/// The lattice coordinates' own box, [0, 1]^3.
core::AxisBox unit_box();

}  // namespace cdpr::studies
