// Independent reference implementation of the model pinned down in
// /work/shared/MODEL.md (IGM_S, IGM_E for SR / DR / no joint, statics,
// elasticity, DEGM_E, CDPR4 three-cable sets, default feasibility).
//
// Used only by the tests, to cross-check the main implementation at random
// points.  It deliberately shares no code and no formulation with core/:
//   * everything is done with full 3-D vectors; no 2-D (s, z) pulley-plane
//     coordinates and no angles (no atan2 / acos for the tangent points);
//   * a tangent point from an external point Q is built as
//       T = H + r_p * ( (r_p/d) w  +/-  sqrt(1 - (r_p/d)^2) (m x w) ),
//     w = unit(Q - H), m = z x u the normal of the pulley plane, then picked
//     with MODEL.md's travel-direction test, the travel direction at T being
//     m x unit(T - H) (clockwise in MODEL.md's (s, z) picture);
//   * the wrap angle is the signed 3-D angle between the two radii about -m;
//   * DEGM_E is solved as one 3x3 system by a damped Newton iteration with a
//     central finite-difference Jacobian and a backtracking line search,
//     started at p_des, until max |residual| < 1e-12 m.
//
// Readings taken where MODEL.md leaves room (documented here on purpose):
//   * joint == 0 ("none") ignores h and r_p and returns the standard model.
//   * "low branch" = at the solution P is strictly below every active swivel
//     point A_i (P_z < A_iz).
//   * Invalid geometry (P on a swivel axis, P or C inside / on a sheave)
//     makes ref_L_TE return NaN.
//   * For a robot with m != 3 cables the candidate sets are all triples whose
//     top-view triangle contains p_des (for m = 4 these are exactly the four
//     triangles of MODEL.md §5), listed in lexicographic order.
//
// Header-only; depends only on Eigen and the standard library.
#pragma once

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace cdpr {
namespace reference {

struct RefRobot {
    std::vector<Eigen::Vector3d> A, C;
    double mass = 300, g = 9.81, E = 102.2e9, diameter = 0.004, max_tension = 5140;
    int joint = 0; /*0 none,1 sr,2 dr*/
    double h = 0.1, r_p = 0.0665;
};

namespace detail {

inline RefRobot make_vertical(const std::vector<Eigen::Vector3d>& tops) {
    RefRobot r;
    r.A = tops;
    for (const auto& a : tops) r.C.emplace_back(a.x(), a.y(), 0.0);
    return r;
}

}  // namespace detail

// MODEL.md §1: equilateral prism, side 5, height 5, A_i at 210°, 330°, 90°.
inline RefRobot ref_cdpr3() {
    const double pi = std::acos(-1.0);
    const double R = 5.0 / std::sqrt(3.0);
    std::vector<Eigen::Vector3d> tops;
    for (double deg : {210.0, 330.0, 90.0}) {
        const double a = deg * pi / 180.0;
        tops.emplace_back(R * std::cos(a), R * std::sin(a), 5.0);
    }
    return detail::make_vertical(tops);
}

// MODEL.md §1: cube of side 5.
inline RefRobot ref_cdpr4() {
    return detail::make_vertical({Eigen::Vector3d(-2.5, -2.5, 5), Eigen::Vector3d(2.5, -2.5, 5),
                                  Eigen::Vector3d(2.5, 2.5, 5), Eigen::Vector3d(-2.5, 2.5, 5)});
}

// MODEL.md §2 (eq. 2).
inline double ref_L_TS(const RefRobot& r, int i, const Eigen::Vector3d& p) {
    return (p - r.A[i]).norm() + (r.A[i] - r.C[i]).norm();
}

namespace detail {

struct CableGeom {
    bool ok = false;
    Eigen::Vector3d D, K, H;
    double length = 0;  // L_TE,i
};

// One cable of the extended model, all in 3-D.
inline CableGeom cable(const RefRobot& r, int i, const Eigen::Vector3d& P) {
    CableGeom g;
    const Eigen::Vector3d& A = r.A[i];
    const Eigen::Vector3d& C = r.C[i];
    const Eigen::Vector3d ez(0, 0, 1);

    const double rp = (r.joint == 0) ? 0.0 : r.r_p;
    const double hh = (r.joint == 0) ? 0.0 : r.h;

    Eigen::Vector3d horiz = P - A;
    horiz.z() = 0;
    const double hn = horiz.norm();
    if (!(hn > 1e-12)) return g;  // on the swivel axis: not accessible
    const Eigen::Vector3d u = horiz / hn;

    if (r.joint == 0 || rp == 0.0) {
        // Sheave of zero radius: the cable passes through H.
        Eigen::Vector3d H = A;
        if (r.joint == 1) H = A + hh * u;
        if (r.joint == 2) H = A + hh * ((C - A).normalized() + (P - A).normalized()).normalized();
        g.H = H; g.D = H; g.K = H;
        g.length = (P - H).norm() + (H - C).norm();
        g.ok = true;
        return g;
    }

    // Pulley centre.
    Eigen::Vector3d H;
    if (r.joint == 1) {
        H = A + hh * u;  // horizontal lever arm
    } else {
        const Eigen::Vector3d bis = (C - A).normalized() + (P - A).normalized();
        const double bn = bis.norm();
        if (!(bn > 1e-14)) return g;
        H = A + hh * (bis / bn);  // paper's bisector of phi_i
    }

    // Normal of the pulley plane, oriented so that m x (radius) is the
    // cable's travel direction (clockwise over the top seen with u to the
    // right and z up).
    const Eigen::Vector3d m = ez.cross(u);

    auto tangents = [&](const Eigen::Vector3d& Q, Eigen::Vector3d& T1, Eigen::Vector3d& T2) {
        const Eigen::Vector3d v = Q - H;
        const double d = v.norm();
        if (!(d > rp)) return false;
        const Eigen::Vector3d w = v / d;
        const Eigen::Vector3d wp = m.cross(w);
        const double c = rp / d;
        const double s = std::sqrt(std::max(0.0, 1.0 - c * c));
        T1 = H + rp * (c * w + s * wp);
        T2 = H + rp * (c * w - s * wp);
        return true;
    };
    auto travel = [&](const Eigen::Vector3d& T) { return m.cross((T - H) / rp); };

    Eigen::Vector3d D1, D2, K1, K2;
    if (!tangents(P, D1, D2)) return g;
    if (!tangents(C, K1, K2)) return g;
    // D: leaving point, travel direction points towards P.
    const Eigen::Vector3d D = ((P - D1).dot(travel(D1)) > 0) ? D1 : D2;
    // K: arriving point, travel direction continues the segment C -> K.
    const Eigen::Vector3d K = ((K1 - C).dot(travel(K1)) > 0) ? K1 : K2;

    // Wrap angle = clockwise arc from K to D = counter-clockwise angle from
    // D to K in the (u, z) orientation, whose normal is u x z = -m.
    const Eigen::Vector3d rD = (D - H) / rp, rK = (K - H) / rp;
    const double sn = rD.cross(rK).dot(-m);
    const double cs = rD.dot(rK);
    const double two_pi = 2.0 * std::acos(-1.0);
    double gamma = std::atan2(sn, cs);
    if (gamma < 0) gamma += two_pi;

    g.H = H; g.D = D; g.K = K;
    g.length = (P - D).norm() + (K - C).norm() + gamma * rp;
    g.ok = true;
    return g;
}

}  // namespace detail

// MODEL.md §3 (eq. 5); paper's DR bisector.  NaN where not accessible.
inline double ref_L_TE(const RefRobot& r, int i, const Eigen::Vector3d& p) {
    const auto g = detail::cable(r, i, p);
    return g.ok ? g.length : std::numeric_limits<double>::quiet_NaN();
}

struct RefSetResult {
    std::array<int, 3> set;
    bool converged;
    Eigen::Vector3d p;
    double error;
    Eigen::Vector3d tensions;
    bool feasible;
};
struct RefPointResult {
    std::vector<RefSetResult> candidates;
    int best = -1;
};

namespace detail {

// Residual of DEGM_E for one active set.  Returns false if the geometry or
// the statics is not defined at p.
inline bool residual(const RefRobot& r, const std::array<int, 3>& set, const Eigen::Vector3d& L0,
                     const Eigen::Vector3d& p, Eigen::Vector3d& F, Eigen::Vector3d& t) {
    const double pi = std::acos(-1.0);
    const double ES = r.E * pi * r.diameter * r.diameter / 4.0;
    Eigen::Matrix3d U;
    Eigen::Vector3d LTE;
    for (int k = 0; k < 3; ++k) {
        const auto g = cable(r, set[k], p);
        if (!g.ok) return false;
        const Eigen::Vector3d e = p - g.D;
        const double en = e.norm();
        if (!(en > 0)) return false;
        U.col(k) = e / en;
        LTE(k) = g.length;
    }
    const Eigen::Vector3d w(0, 0, -r.mass * r.g);
    Eigen::FullPivLU<Eigen::Matrix3d> lu(U);
    if (!lu.isInvertible()) return false;
    t = lu.solve(w);
    for (int k = 0; k < 3; ++k) F(k) = LTE(k) - L0(k) * (1.0 + t(k) / ES);
    return F.allFinite() && t.allFinite();
}

inline RefSetResult solve_set(const RefRobot& r, const std::array<int, 3>& set,
                              const Eigen::Vector3d& p_des) {
    RefSetResult res;
    res.set = set;
    res.converged = false;
    res.feasible = false;
    res.p = p_des;
    res.error = std::numeric_limits<double>::quiet_NaN();
    res.tensions.setConstant(std::numeric_limits<double>::quiet_NaN());

    Eigen::Vector3d L0;
    for (int k = 0; k < 3; ++k) L0(k) = ref_L_TS(r, set[k], p_des);

    Eigen::Vector3d p = p_des, F, t;
    if (!residual(r, set, L0, p, F, t)) return res;

    const double tol = 1e-12, fd = 1e-6, max_step = 0.5;
    bool conv = F.cwiseAbs().maxCoeff() < tol;
    for (int it = 0; it < 200 && !conv; ++it) {
        Eigen::Matrix3d J;
        bool jok = true;
        for (int j = 0; j < 3 && jok; ++j) {
            Eigen::Vector3d pp = p, pm = p, Fp, Fm, tt;
            pp(j) += fd;
            pm(j) -= fd;
            jok = residual(r, set, L0, pp, Fp, tt) && residual(r, set, L0, pm, Fm, tt);
            if (jok) J.col(j) = (Fp - Fm) / (2 * fd);
        }
        if (!jok) break;
        Eigen::FullPivLU<Eigen::Matrix3d> lu(J);
        if (!lu.isInvertible()) break;
        Eigen::Vector3d dp = -lu.solve(F);
        if (dp.norm() > max_step) dp *= max_step / dp.norm();

        // Damping: halve the step until the residual norm decreases.
        double lambda = 1.0;
        bool accepted = false;
        const double f0 = F.norm();
        for (int ls = 0; ls < 40; ++ls, lambda *= 0.5) {
            Eigen::Vector3d pn = p + lambda * dp, Fn, tn;
            if (residual(r, set, L0, pn, Fn, tn) && Fn.norm() < f0) {
                p = pn; F = Fn; t = tn;
                accepted = true;
                break;
            }
        }
        if (!accepted) break;
        conv = F.cwiseAbs().maxCoeff() < tol;
    }

    res.p = p;
    res.error = (p - p_des).norm();
    res.tensions = t;
    res.converged = conv;
    if (!conv) return res;

    bool feas = true;
    for (int k = 0; k < 3; ++k) {
        const int i = set[k];
        if (!(p.z() < r.A[i].z())) feas = false;           // low branch
        if (!cable(r, i, p).ok) feas = false;               // valid tangents
        if (!(t(k) <= r.max_tension)) feas = false;         // T_a
    }
    res.feasible = feas;
    return res;
}

inline bool in_triangle_xy(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                           const Eigen::Vector3d& c, const Eigen::Vector3d& q) {
    auto cross = [](const Eigen::Vector3d& o, const Eigen::Vector3d& x, const Eigen::Vector3d& y) {
        return (x.x() - o.x()) * (y.y() - o.y()) - (x.y() - o.y()) * (y.x() - o.x());
    };
    const double d1 = cross(a, b, q), d2 = cross(b, c, q), d3 = cross(c, a, q);
    const double eps = 1e-12;
    const bool has_neg = (d1 < -eps) || (d2 < -eps) || (d3 < -eps);
    const bool has_pos = (d1 > eps) || (d2 > eps) || (d3 > eps);
    return !(has_neg && has_pos);
}

}  // namespace detail

// MODEL.md §5/§6: candidate sets, DEGM_E on each, default feasibility, best
// = feasible candidate with the smallest ||p - p_des||.
inline RefPointResult ref_solve(const RefRobot& r, const Eigen::Vector3d& p_des) {
    RefPointResult out;
    const int m = static_cast<int>(r.A.size());
    std::vector<std::array<int, 3>> sets;
    if (m == 3) {
        sets.push_back({0, 1, 2});
    } else {
        for (int a = 0; a < m; ++a)
            for (int b = a + 1; b < m; ++b)
                for (int c = b + 1; c < m; ++c)
                    if (detail::in_triangle_xy(r.A[a], r.A[b], r.A[c], p_des))
                        sets.push_back({a, b, c});
    }
    for (const auto& s : sets) {
        out.candidates.push_back(detail::solve_set(r, s, p_des));
        const auto& c = out.candidates.back();
        if (c.feasible &&
            (out.best < 0 || c.error < out.candidates[static_cast<std::size_t>(out.best)].error))
            out.best = static_cast<int>(out.candidates.size()) - 1;
    }
    return out;
}

}  // namespace reference
}  // namespace cdpr
