// Response-surface designs: run counts, alpha and levels of each central composite kind,
// Box-Behnken's edges, grids; bad sizes refused.
#include <catch2/catch.hpp>

#include <cmath>

#include "doe/response_surface_design.hpp"

using namespace cdpr;
using Catch::Matchers::Contains;

TEST_CASE("Response-surface designs: central composites, Box-Behnken and grids", "[doe][rsm]") {
  const doe::SurfaceDesign rotatable = doe::central_composite(2, doe::CompositeKind::kCircumscribed, 5);
  CHECK(rotatable.coded.rows() == 4 + 4 + 5);
  CHECK(rotatable.alpha == Approx(std::sqrt(2.0)));
  CHECK(rotatable.reach() == Approx(std::sqrt(2.0)));
  CHECK(rotatable.name == "central composite (circumscribed, alpha = 1.41421)");
  // Rotatable: every axial and corner point at the same distance from the centre for k = 2.
  for (Eigen::Index r = 0; r < 8; ++r) CHECK(rotatable.coded.row(r).norm() == Approx(std::sqrt(2.0)));

  const doe::SurfaceDesign face = doe::central_composite(3, doe::CompositeKind::kFaceCentred, 2);
  CHECK(face.coded.rows() == 8 + 6 + 2);
  CHECK(face.alpha == 1.0);
  CHECK(face.reach() == 1.0);
  const doe::SurfaceDesign inscribed = doe::central_composite(3, doe::CompositeKind::kInscribed, 1);
  CHECK(inscribed.reach() == Approx(1.0));
  CHECK(inscribed.coded(0, 0) == Approx(-1.0 / std::pow(8.0, 0.25)));
  CHECK(inscribed.alpha == Approx(std::pow(8.0, 0.25)));

  const doe::SurfaceDesign bbd = doe::box_behnken(3, 3);
  CHECK(bbd.coded.rows() == 12 + 3);
  for (Eigen::Index r = 0; r < 12; ++r) CHECK((bbd.coded.row(r).array() == 0.0).count() == 1);  // on an edge's midpoint
  CHECK(doe::box_behnken(4, 0).coded.rows() == 24);
  CHECK(doe::box_behnken(5, 0).coded.rows() == 40);

  const doe::SurfaceDesign three = doe::grid_design({3, 3, 3});
  CHECK(three.name == "three-level factorial");
  CHECK(three.coded.rows() == 27);
  CHECK(three.coded.row(1) == Eigen::RowVector3d(0, -1, -1));  // the first factor fastest
  CHECK(doe::grid_design({5, 2}).coded.rows() == 10);

  CHECK_THROWS_WITH(doe::central_composite(1, doe::CompositeKind::kFaceCentred, 0), Contains("1 factors; it takes 2 to 8"));
  CHECK_THROWS_WITH(doe::central_composite(2, doe::CompositeKind::kFaceCentred, 0, 1.5), Contains("alpha = 1, not 1.5"));
  CHECK_THROWS_WITH(doe::box_behnken(6, 0), Contains("6 factors; it takes 3 to 5"));
  CHECK_THROWS_WITH(doe::grid_design({3, 1}), Contains("at least 2 levels"));
  CHECK_THROWS_WITH(doe::central_composite(2, doe::CompositeKind::kInscribed, -1), Contains("-1 must be >= 0"));
}
