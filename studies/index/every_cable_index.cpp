// The fast rule for robots whose equilibrium holds every cable (a rigid platform, or a point
// mass under --cables all): no set is chosen, so the index is one integral of each point's
// equilibrium, and it is taken by a rank-1 lattice rule (sensitivity/lattice_rule.hpp) in the
// coordinates u of the graded box (studies/index/graded_box.hpp), every point solved.
//
// Why not the point-mass robots' cell interpolants: where one more cable goes slack the
// errors climb in layers, a few centimetres thick along the box's faces and 0.1-0.2 m thick
// inside it where the platform hangs on five cables and swings (CoGiRo: 33 to 109 mrad within
// 0.25 m). A lattice of quadratic cells at 1/50 of the grid's solves puts its nodes up to
// 1.8 m apart and integrates such layers to 0.08 mm / 0.15 mrad at best. The graded map
// crowds the points towards the faces and makes the integrand vanish with its slope there
// (periodic), which is what lattice rules need to converge fast; a lattice rule's points have
// N distinct coordinates along every axis, where a tensor rule of the same N has N^(1/3), so
// it resolves the layers' positions far better (docs/performance.md "Every cable in the
// equilibrium"). The generating vector weights each axis by its length squared. Feasibility
// (the tension limits at the solved pose) is each point's own. The rule on the even-k points,
// itself a lattice of N/2 points, estimates the error.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <mutex>
#include <utility>
#include <vector>

#include "sensitivity/lattice_rule.hpp"
#include "studies/index/cell_sums.hpp"
#include "studies/index/global_index.hpp"
#include "studies/index/graded_box.hpp"

namespace cdpr::studies {

namespace {

// The search's weight of each axis: (length / longest)^2, since the errors vary on the same
// scale in metres along every axis, so faster per unit of u along a longer one.
std::vector<double> axis_weights(const core::AxisBox& box) {
  const core::Vec3 length = box.max - box.min;
  const double longest = length.maxCoeff();
  return {std::pow(length.x() / longest, 2), std::pow(length.y() / longest, 2), std::pow(length.z() / longest, 2)};
}

core::Vec3 lattice_point(const sensitivity::RankOneLattice& lattice, std::int64_t k) {
  const Eigen::VectorXd u = lattice.point(k);
  return {u[0], u[1], u[2]};
}

// The lattice and the order its points are solved in: a rigid platform's solve starts from
// the point solved before it (studies/evaluation/warm_chain.hpp), and the lattice's own order,
// k, jumps across the box.
struct OrderedLattice {
  sensitivity::RankOneLattice lattice;
  std::vector<std::int64_t> order;  ///< the points k = 1 .. N-1, each near the one before
  std::vector<core::Vec3> u;        ///< u[k - 1]: point k's coordinates, for every index of the lattice
};

// The search costs about 0.1 s at K = 8 and a study asks for the same box's rule hundreds of
// times (the (r_p, h) maps): each (N, weights) is searched and ordered once per process. The
// search runs outside the lock (it is a parallel loop, whose threads may come back here); a
// thread that finds it stored meanwhile keeps the stored one, the same vector.
const OrderedLattice& lattice_for(std::int64_t points, const std::vector<double>& weights) {
  static std::mutex mutex;
  static std::map<std::pair<std::int64_t, std::vector<double>>, OrderedLattice> found;
  const auto key = std::make_pair(points, weights);
  {
    const std::lock_guard<std::mutex> lock(mutex);
    const auto it = found.find(key);
    if (it != found.end()) return it->second;
  }
  OrderedLattice searched{sensitivity::embedded_lattice(points, weights), {}, {}};
  searched.order = sensitivity::boustrophedon_order(searched.lattice);
  for (std::int64_t k = 1; k < searched.lattice.points; ++k) searched.u.push_back(lattice_point(searched.lattice, k));
  const std::lock_guard<std::mutex> lock(mutex);
  return found.emplace(key, std::move(searched)).first->second;
}

}  // namespace

GlobalIndex every_cable_surrogate_index(const StudyContext& ctx, const core::AxisBox& box,
                                        const IndexSettings& settings, const std::string& name) {
  validate(settings);
  const GradedBox graded(box);
  const OrderedLattice& ordered = lattice_for(every_cable_lattice_points(settings.cells), axis_weights(box));
  const sensitivity::RankOneLattice& lattice = ordered.lattice;
  // The point k = 0 is the corner u = 0, where the Jacobian, and so its weight, vanishes: it
  // is not solved. points[i] is lattice point k = ordered.order[i].
  std::vector<core::Vec3> points;
  points.reserve(ordered.order.size());
  for (const std::int64_t k : ordered.order) points.push_back(graded.position(ordered.u[static_cast<std::size_t>(k - 1)]));
  const std::vector<EveryCableRecord> solved = ctx.evaluate_every_cable(name, points, kLatticeNeighbour);
  std::vector<EveryCableRecord> records(solved.size());  // records[k - 1]: lattice point k's
  for (std::size_t i = 0; i < solved.size(); ++i) records[static_cast<std::size_t>(ordered.order[i] - 1)] = solved[i];
  CellSums all, even;  // every point; the N/2-point lattice of the even k
  for (std::int64_t k = 1; k < lattice.points; ++k) {
    const PointRecord& r = records[static_cast<std::size_t>(k - 1)].point;
    if (!r.feasible()) continue;
    const double volume = graded.jacobian(ordered.u[static_cast<std::size_t>(k - 1)]);  // the volume its u stands for
    const CellSums here{volume * r.error, volume * r.orientation_error, volume};
    all += here;
    if (k % 2 == 0) even += here;
  }
  std::vector<PointRecord> nodes;
  nodes.reserve(records.size());
  for (const EveryCableRecord& r : records) nodes.push_back(r.point);
  const double n = static_cast<double>(lattice.points);
  GlobalIndex g = surrogate_result(all.scaled(1.0 / n), even.scaled(2.0 / n), box, nodes, ctx.robot.rigid_platform());
  for (const PointRecord& r : nodes) g.solves += r.status != PointStatus::kOutsideFrame;
  g.set_solves = g.solves;
  return g;
}

}  // namespace cdpr::studies
