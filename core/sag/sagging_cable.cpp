#include "core/sag/sagging_cable.hpp"

#include <fmt/format.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/cable/cable_geometry.hpp"

namespace cdpr::core {

namespace {

using Jet4 = ceres::Jet<double, 4>;
using Jet2 = ceres::Jet<double, 2>;  // P's plane coordinates

// The cable in its pulley plane (coordinates (s, z) from A): P and what the sheave's place
// depends on it (S: double, or Jet2 for the derivatives of a DR pulley's in P), and the constants.
template <typename S>
struct SheavePlaneT {
  Vec2T<S> P, H, K;
  S theta_K = S(0.0);                  // the angle of H K: the wrap is theta_K - theta_D, mod 2 pi
  S dead = S(0.0), dead_cos = S(1.0);  // l_d = |K - C| and its angle's cosine to the vertical
  PulleyDesign pulley;
  Vec2T<double> Cp = Vec2T<double>::Zero();  // the winch C
  double radius = 0.0, L0 = 0.0, EA = 0.0, w = 0.0;
  Vec3 u = Vec3::Zero();  // the plane's horizontal unit vector
  // The exact universal joint (--exact-dr): the lever arm bisects K -> C and the catenary's own
  // direction at D, so the centre moves with theta_D (H, K above: the straight cable's, a start).
  bool exact = false;
  double lever_arm = 0.0;
  // +1 where P is beyond the tangent point D (s grows from D to P), -1 where the cable leaves the
  // sheave's inner side towards the swivel axis: the catenary, written for a span >= 0, is
  // mirrored, its horizontal force H > 0 then pointing towards -s.
  double side = 1.0;
};
using SheavePlane = SheavePlaneT<double>;

// K, its angle and the dead part for the centre c->H. False where C is inside the sheave.
template <typename S>
bool place_arriving_side(SheavePlaneT<S>* c) {
  using std::atan2;
  using std::sqrt;
  const Vec2T<S> Cp = c->Cp.template cast<S>();
  Vec2T<S> e_K(S(0.0), S(0.0));
  if (c->radius > 0.0 && !detail::tangent_radial<S>(Cp - c->H, c->radius, -1.0, &e_K)) return false;
  c->K = c->H + c->radius * e_K;
  c->theta_K = atan2(e_K.y(), e_K.x());
  const Vec2T<S> KC = c->K - Cp;
  c->dead = sqrt(KC.squaredNorm());
  c->dead_cos = value_of(c->dead) > 0.0 ? S(KC.y() / c->dead) : S(1.0);
  return true;
}

// Places the sheave for P: its centre H (fixed for SR and none; for DR the paper's bisector of
// the rays A -> C and A -> P, MODEL.md §3), K and the dead part. False where C is inside it.
template <typename S>
bool place_sheave(const Vec2T<S>& P, SheavePlaneT<S>* c) {
  c->P = P;
  c->H = pulley_centre<S>(c->pulley, P);
  return place_arriving_side(c);
}

// What the equations need of the sheave: its centre, K's angle and the dead part.
template <typename T>
struct SheaveState {
  Vec2T<T> H, K;
  T theta_K, dead, dead_cos;
};

// How far two iterates are apart, Jet derivatives included: an iteration started on its fixed
// point (a weightless cable from the straight centre) has its value at once, its derivatives not.
inline double iterate_change(double a, double b) { return std::abs(a - b); }
template <int N>
double iterate_change(const ceres::Jet<double, N>& a, const ceres::Jet<double, N>& b) {
  return std::max(std::abs(a.a - b.a), (a.v - b.v).cwiseAbs().maxCoeff());
}

// The exact universal joint's sheave for a leaving angle theta: the fixed point
// H = h unit(unit(C - K(H)) + t(theta)), t = (sin theta, -cos theta) the cable's direction at D,
// from the straight cable's centre; a contraction (the direction from K to C turns far less
// than H moves), iterated until neither the values nor the Jets' derivatives change. False
// where C falls inside the sheave.
template <typename T, typename S>
bool exact_sheave(const SheavePlaneT<S>& c, const T& theta, SheaveState<T>* out) {
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  const Vec2T<T> Cp = c.Cp.template cast<T>(), t_D(sin(theta), -cos(theta));
  Vec2T<T> H(T(value_of(c.H.x())), T(value_of(c.H.y()))), e_K;
  for (int it = 0; it < 100; ++it) {
    if (!detail::tangent_radial<T>(Cp - H, c.radius, -1.0, &e_K)) return false;
    const Vec2T<T> next = c.lever_arm * detail::unit_2d<T>(detail::unit_2d<T>(Cp - (H + c.radius * e_K)) + t_D);
    const double change = std::max(iterate_change(next.x(), H.x()), iterate_change(next.y(), H.y()));
    H = next;
    if (!(change >= 1e-15)) break;
  }
  if (!detail::tangent_radial<T>(Cp - H, c.radius, -1.0, &e_K)) return false;
  out->K = H + c.radius * e_K;
  const Vec2T<T> KC = out->K - Cp;
  out->H = H;
  out->theta_K = atan2(e_K.y(), e_K.x());
  out->dead = sqrt(KC.squaredNorm());
  out->dead_cos = KC.y() / out->dead;
  return true;
}

// A fixed centre's sheave state, in the plane's own scalar: its constants then stay out of the
// Jets of the unknowns (typing them as Jets cost the solve about 5 %).
template <typename S>
SheaveState<S> fixed_sheave(const SheavePlaneT<S>& c) {
  return {c.H, c.K, c.theta_K, c.dead, c.dead_cos};
}

// The four equations on a given sheave state (U: S for a fixed centre, T for the exact DR's).
template <typename T, typename U, typename S>
Eigen::Matrix<T, 4, 1> equations_on(const SheavePlaneT<S>& c, const SheaveState<U>& sheave, const Eigen::Matrix<T, 4, 1>& x) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T &theta = x[0], &H = x[1], &Ve = x[2], &Lu = x[3];
  const Vec2T<T> e_D(cos(theta), sin(theta));
  const Vec2T<T> D = sheave.H.template cast<T>() + c.radius * e_D;
  const Vec2T<T> along = catenary_point_t<T>(Lu, c.EA, c.w, H, Ve, Lu);
  const Vec2T<T> end = D + Vec2T<T>(c.side * along.x(), along.y()) - c.P.template cast<T>();
  const T V0 = Ve - c.w * Lu;
  const T TD = sqrt(H * H + V0 * V0);
  T gamma(0.0);  // the wrap, in (0, 2 pi] as detail::wrap_angle: none without a sheave
  if (c.radius > 0.0) {
    gamma = sheave.theta_K - theta;
    gamma -= 2.0 * M_PI * (std::ceil(value_of(gamma) / (2.0 * M_PI)) - 1.0);
  }
  const T stretch = 1.0 + TD / c.EA;
  // A fixed exit point (no sheave): D = A, and theta is pinned to keep the system square.
  const T tangency = c.radius > 0.0 ? (-c.side * H * cos(theta) - V0 * sin(theta)) / TD : theta;
  // The dead part: l_d = l0 (1 + T_D / E S) - w cos(kappa) l0^2 / (2 E S), solved for l0 stably.
  const T dead0 = 2.0 * sheave.dead / (stretch + sqrt(stretch * stretch - 2.0 * c.w * sheave.dead_cos * sheave.dead / c.EA));
  Eigen::Matrix<T, 4, 1> F;
  F << end.x(), end.y(), tangency, Lu + gamma * c.radius / stretch + dead0 - c.L0;
  return F;
}

// F(theta_D, H, V_e, L_u): the catenary's end at P (2, m), the tangency at D (rad), the
// unstretched length (m); not a number where the exact DR's sheave cannot be placed.
template <typename T, typename S = double>
Eigen::Matrix<T, 4, 1> equations(const SheavePlaneT<S>& c, const Eigen::Matrix<T, 4, 1>& x) {
  if (!c.exact) return equations_on<T, S, S>(c, fixed_sheave(c), x);
  SheaveState<T> sheave;
  if (!exact_sheave<T, S>(c, x[0], &sheave)) return Eigen::Matrix<T, 4, 1>::Constant(T(std::numeric_limits<double>::quiet_NaN()));
  return equations_on<T, T, S>(c, sheave, x);
}

// The largest equation, in m (the tangency times L0); infinite where one is not a number.
double size_of(const SheavePlane& c, const Eigen::Vector4d& F) {
  if (!F.allFinite()) return std::numeric_limits<double>::infinity();
  return std::max({std::abs(F[0]), std::abs(F[1]), c.L0 * std::abs(F[2]), std::abs(F[3])});
}

// dF/dx by Jets.
Eigen::Matrix4d jacobian(const SheavePlane& c, const Eigen::Vector4d& x) {
  Eigen::Matrix<Jet4, 4, 1> xj;
  for (int k = 0; k < 4; ++k) xj[k] = Jet4(x[k], k);
  const Eigen::Matrix<Jet4, 4, 1> Fj = equations<Jet4>(c, xj);
  Eigen::Matrix4d J;
  for (int k = 0; k < 4; ++k) J.row(k) = Fj[k].v.transpose();
  return J;
}

// The straight cable at P: its leaving angle, tension and useful unstretched length, and the
// span from its tangent point D to P in the catenary's frame (x along the side).
struct StraightCable {
  double theta = 0.0, tension = 0.0, useful = 0.0, x_e = 0.0, z_e = 0.0, length = 0.0;
};

StraightCable straight_cable(const SheavePlane& c) {
  Vec2T<double> e_D(1.0, 0.0);
  if (c.radius > 0.0) detail::tangent_radial<double>(c.P - c.H, c.radius, +1.0, &e_D);
  const Vec2T<double> D = c.H + c.radius * e_D;
  StraightCable s;
  s.length = (c.P - D).norm();
  double gamma = 0.0;
  if (c.radius > 0.0) gamma = detail::wrap_angle<double>(e_D, (c.K - c.H) / c.radius);
  const double straight = s.length + c.dead + gamma * c.radius;  // L_TE, eq. (5)
  s.tension = std::max(c.EA * (straight / c.L0 - 1.0), c.w * s.length + 1.0);
  s.useful = s.length / (1.0 + s.tension / c.EA);
  s.theta = c.radius > 0.0 ? std::atan2(e_D.y(), e_D.x()) : 0.0;
  s.x_e = c.side * (c.P.x() - D.x());
  s.z_e = c.P.y() - D.y();
  return s;
}

// The parabola through the straight cable's D (first order in w): the chord's tension on
// average, the end's vertical force w L_u / 2 above the mean. Cheap, and close where the sag is small.
Eigen::Vector4d parabola_start(const SheavePlane& c, const StraightCable& s) {
  return {s.theta, s.tension * s.x_e / s.length, s.tension * s.z_e / s.length + 0.5 * c.w * s.useful, s.useful};
}

// The catenary solved through the straight cable's D: where the sag is large.
Eigen::Vector4d catenary_start(const SheavePlane& c, const StraightCable& s) {
  const CatenarySolution solved = solve_catenary({s.useful, c.EA, c.w}, s.x_e, s.z_e);
  return {s.theta, solved.forces.horizontal, solved.forces.vertical_end, s.useful};
}

// The exact universal joint's sheave for the straight cable (as cable_geometry's): where the
// catenary starts from.
bool place_exact_straight_sheave(SheavePlane* c) {
  c->lever_arm = effective_lever_arm(c->pulley);
  detail::PlaneSheave<double> sheave{c->H, Vec2T<double>::Zero(), Vec2T<double>::Zero()};
  if (!sheave.tangents(c->P, c->Cp, c->radius) ||
      !detail::solve_exact_lever_arm<double>(c->P, c->Cp, c->lever_arm, c->radius, &sheave)) {
    return false;
  }
  c->H = sheave.H;
  return place_arriving_side(c);
}

// The cable's plane at P; false where the sheave cannot be placed (C inside it).
bool sheave_plane(const Robot& robot, int i, const Vec3& P, double unstretched, double w, bool exact_dr, SheavePlane* c) {
  if (!(w >= 0.0) || !std::isfinite(w)) throw std::invalid_argument(fmt::format("cable weight per length w = {} N/m must be >= 0", w));
  if (!(unstretched > 0.0) || !std::isfinite(unstretched)) {
    throw std::invalid_argument(fmt::format("cable {}: unstretched length {} m must be finite and > 0", i + 1, unstretched));
  }
  const Vec3& A = robot.pulleys[static_cast<std::size_t>(i)];
  const Vec3& C = robot.winches[static_cast<std::size_t>(i)];
  const Eigen::Vector2d d = (P - A).head<2>();
  if (!(d.norm() > 1e-12)) return false;  // on the swivel axis: no pulley plane (as cable_geometry)
  c->u = Vec3(d.x(), d.y(), 0.0) / d.norm();
  c->pulley = robot.pulley_of(i);
  c->radius = effective_radius(c->pulley);
  c->Cp = Vec2T<double>(0.0, C.z() - A.z());
  c->L0 = unstretched;
  c->EA = robot.axial_stiffness(i);
  c->w = w;
  if (!place_sheave<double>(Vec2T<double>(d.norm(), P.z() - A.z()), c)) return false;
  if (c->radius == 0.0) return true;
  c->exact = exact_dr && has_exact_equilibrium(c->pulley.joint);
  if (c->exact && !place_exact_straight_sheave(c)) return false;
  Vec2T<double> e_D;  // the straight cable's tangent point tells the side
  if (!detail::tangent_radial<double>(c->P - c->H, c->radius, +1.0, &e_D)) return false;  // P inside the sheave
  c->side = c->P.x() >= (c->H + c->radius * e_D).x() ? 1.0 : -1.0;
  return true;
}

// Newton's method from x on the four equations, halving steps that would make H or L_u <= 0
// or not reduce the largest equation; once within the tolerance, one more full step (the
// forces to round-off: 1e-12 m of the end is still 1e-6 N on a stiff cable; from within the
// tolerance of a simple root it only gets closer, so F keeps the equations before it, an upper
// bound). Returns the iterations; x and F hold the last iterate, lu the factors of the last
// Jacobian evaluated (at x before the polish, or up to two steps before x: the force Jacobian
// built from it is then off by about the last step, relative).
using Lu4 = Eigen::PartialPivLU<Eigen::Matrix4d>;
int newton(const SheavePlane& c, double tolerance, Eigen::Vector4d* x, Eigen::Vector4d* F, Lu4* lu) {
  *F = equations<double>(c, *x);
  int iterations = 0;
  for (; iterations < 50 && size_of(c, *F) > tolerance; ++iterations) {
    lu->compute(jacobian(c, *x));
    const Eigen::Vector4d step = -lu->solve(*F);
    double t = 1.0;
    Eigen::Vector4d next = *x + step, F_next = *F;
    for (int halvings = 0; halvings < 40; ++halvings, t *= 0.5) {
      next = *x + t * step;
      if (next[1] <= 0.0 || next[3] <= 0.0) continue;
      F_next = equations<double>(c, next);
      if (size_of(c, F_next) < size_of(c, *F)) break;
    }
    if (!(size_of(c, F_next) < size_of(c, *F))) break;
    *x = next;
    *F = F_next;
  }
  if (!(size_of(c, *F) <= tolerance)) return iterations;
  if (iterations > 0 && size_of(c, *F) <= 1e-3 * tolerance) return iterations;  // at round-off already
  // After a step, the Jacobian one step back polishes as well as a new one: the error left is
  // that step times the error, both tiny in Newton's quadratic basin.
  if (iterations == 0) lu->compute(jacobian(c, *x));
  const Eigen::Vector4d polished = *x - lu->solve(*F);
  if (polished[1] > 0.0 && polished[3] > 0.0) *x = polished;
  return iterations + 1;
}

// dF/d(s_P, z_P): P enters "end - P" only, unless the sheave's centre moves with it (DR),
// whose equations are differentiated by Jets in P at the solved unknowns.
Eigen::Matrix<double, 4, 2> equations_by_P(const SheavePlane& c, const Eigen::Vector4d& x) {
  Eigen::Matrix<double, 4, 2> dF = Eigen::Matrix<double, 4, 2>::Zero();
  if (!centre_moves_in_plane(c.pulley.joint) || c.exact) {  // the exact centre moves with theta_D only
    dF.topRows<2>() = -Eigen::Matrix2d::Identity();
    return dF;
  }
  SheavePlaneT<Jet2> cj;
  cj.pulley = c.pulley;
  cj.Cp = c.Cp;
  cj.radius = c.radius;
  cj.L0 = c.L0;
  cj.EA = c.EA;
  cj.w = c.w;
  cj.side = c.side;
  place_sheave<Jet2>(Vec2T<Jet2>(Jet2(c.P.x(), 0), Jet2(c.P.y(), 1)), &cj);
  const Eigen::Matrix<Jet2, 4, 1> Fj = equations<Jet2, Jet2>(cj, x.cast<Jet2>());
  for (int k = 0; k < 4; ++k) dF.row(k) = Fj[k].v.transpose();
  return dF;
}

// d unknowns / dP by the implicit function theorem: dx/d(s_P, z_P) = -J^-1 dF/dP, with
// s_P = |(P - A)_xy|, so ds_P/dP = u^T; `lu` holds J's factors from the Newton solve.
Eigen::Matrix<double, 4, 3> unknowns_by_P(const SheavePlane& c, const Eigen::Vector4d& x, const Lu4& lu) {
  const Eigen::Matrix<double, 4, 2> dF = equations_by_P(c, x);
  Eigen::Matrix<double, 4, 2> dx;  // column by column: Eigen's fixed-size vector solve
  dx << -lu.solve(dF.col(0)), -lu.solve(dF.col(1));
  const Eigen::RowVector3d ds(c.u.x(), c.u.y(), 0.0), dz(0.0, 0.0, 1.0);
  return dx.col(0) * ds + dx.col(1) * dz;
}

// d(force on the platform)/dP: H and V_e move with P, and u turns with it.
Mat3 force_jacobian(const SheavePlane& c, const Eigen::Vector4d& x, const Eigen::Matrix<double, 4, 3>& dx) {
  Mat3 du = Mat3::Zero();
  du.topLeftCorner<2, 2>() = (Eigen::Matrix2d::Identity() - c.u.head<2>() * c.u.head<2>().transpose()) / c.P.x();
  return -(c.side * (c.u * dx.row(1) + x[1] * du) + Vec3::UnitZ() * dx.row(2));
}

SaggingCable solved_cable(const Robot& robot, int i, const SheavePlane& c, const Eigen::Vector4d& x,
                          const Lu4& lu, double residual, double tolerance) {
  SaggingCable out;
  out.residual = residual;
  // The tension at D runs along the sheave's travel direction t = (sin theta, -cos theta), not
  // against it: the other root of the tangency has the cable wrapped the other way round.
  const double along_travel = c.side * x[1] * std::sin(x[0]) - (x[2] - c.w * x[3]) * std::cos(x[0]);
  const bool leaves_forward = c.radius == 0.0 || along_travel > 0.0;
  out.status = residual <= tolerance && leaves_forward ? CatenaryStatus::kConverged : CatenaryStatus::kNotConverged;
  out.unknowns = x;
  out.theta_D = x[0];
  out.forces = {x[1], x[2]};
  out.useful_unstretched = x[3];
  out.tension_at_sheave = std::hypot(x[1], x[2] - c.w * x[3]);
  const Vec3& A = robot.pulleys[static_cast<std::size_t>(i)];
  const auto lift = [&](const Vec2T<double>& q) { return Vec3(A + q.x() * c.u + Vec3(0.0, 0.0, q.y())); };
  SheaveState<double> sheave = fixed_sheave(c);
  if (c.exact && !exact_sheave<double, double>(c, x[0], &sheave)) out.status = CatenaryStatus::kNotConverged;
  out.sheave_centre = lift(sheave.H);
  out.K = lift(sheave.K);
  out.D = lift(sheave.H + c.radius * Vec2T<double>(std::cos(x[0]), std::sin(x[0])));
  out.force_on_platform = -(c.side * x[1] * c.u + Vec3(0.0, 0.0, x[2]));
  out.force_on_sheave = c.side * x[1] * c.u + Vec3(0.0, 0.0, x[2] - c.w * x[3]);
  if (out.status == CatenaryStatus::kConverged) {
    out.unknowns_by_P = unknowns_by_P(c, x, lu);
    out.force_jacobian = force_jacobian(c, x, out.unknowns_by_P);
  }
  return out;
}

}  // namespace

SaggingCable sagging_cable(const Robot& robot, int i, const Vec3& P, double unstretched, double weight_per_length,
                           const SaggingCable* near, bool exact_dr) {
  SheavePlane c;
  if (!sheave_plane(robot, i, P, unstretched, weight_per_length, exact_dr, &c)) return {};
  const double tolerance = 1e-12 * std::max(1.0, c.L0);
  Eigen::Vector4d x, F;
  Lu4 lu;
  int iterations = 0;
  const auto solve_from = [&](const Eigen::Vector4d& start) {
    x = start;
    iterations += newton(c, tolerance, &x, &F, &lu);
    SaggingCable out = solved_cable(robot, i, c, x, lu, size_of(c, F), tolerance);
    out.iterations = iterations;
    out.P = P;
    return out;
  };
  if (near != nullptr && near->status == CatenaryStatus::kConverged) {
    // The prediction, then (where a nearly slack cable's forces change too fast for it) the
    // nearby solve itself.
    const Eigen::Vector4d predicted = near->unknowns + near->unknowns_by_P * (P - near->P);
    for (const Eigen::Vector4d& start : {predicted, near->unknowns}) {
      if (!(start[1] > 0.0 && start[3] > 0.0 && start.allFinite())) continue;
      SaggingCable warm = solve_from(start);
      if (warm.status == CatenaryStatus::kConverged) return warm;
    }
  }
  // Cold, where there is no nearby solve or it led elsewhere: the parabola, then the catenary.
  const StraightCable straight = straight_cable(c);
  SaggingCable cold = solve_from(parabola_start(c, straight));
  if (cold.status == CatenaryStatus::kConverged) return cold;
  return solve_from(catenary_start(c, straight));
}

double catenary_sag(const SaggingCable& c, const Vec3& P, double axial_stiffness, double weight_per_length) {
  if (!(weight_per_length > 0.0) || c.status != CatenaryStatus::kConverged) return 0.0;
  // The chord D P in the pulley plane; the catenary's tangent, along (H, V(s)), is parallel to
  // it where V(s) = slope H (clamped to the cable).
  const Vec2T<double> chord((P - c.D).head<2>().norm(), P.z() - c.D.z());
  const double H = c.forces.horizontal, Ve = c.forces.vertical_end, Lu = c.useful_unstretched;
  const double V0 = Ve - weight_per_length * Lu;
  const double s = std::clamp((chord.y() / chord.x() * H - V0) / weight_per_length, 0.0, Lu);
  const Vec2T<double> q = catenary_point_t<double>(Lu, axial_stiffness, weight_per_length, H, Ve, s);
  return std::abs(chord.x() * q.y() - chord.y() * q.x()) / chord.norm();
}

}  // namespace cdpr::core
