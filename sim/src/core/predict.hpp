// Event times from one state at time `now`: pairs (relative motion is linear when both grains
// feel gravity), faces and neighbour-cube exits (parabolas). All through exit_time().
#pragma once
#include <cmath>
#include <utility>

#include "core/roots.hpp"
#include "core/vec.hpp"

namespace chute {

// Pair of radii sum s(t) = S (s0 + gamma t) (gamma = 0 outside preparation).
// f(t) = |dr + dv t|^2 - s(t)^2. Receding pairs (dr.dv >= 0 with no growth) never collide.
template <int D>
inline double pair_time(const Vec<D>& dr, const Vec<D>& dv, double S, double s0, double gamma) {
  const double b = dr.dot(dv);
  if (gamma == 0.0) return pair_exit_time(dv.squaredNorm(), b, dr.squaredNorm() - S * S);
  const double Ss = S * s0, Sg = S * gamma;
  return exit_time(dv.squaredNorm() - Sg * Sg, 2.0 * (b - Ss * Sg), dr.squaredNorm() - Ss * Ss).t;
}

// A pair in which exactly one grain rests on the floor: relative acceleration acc, so
// f(t) = |dr + dv t + acc t^2/2|^2 - S^2 is a quartic. Split [0, horizon] where f' changes sign
// (f' is a cubic: its own monotone pieces come from f'' = 0) and bisect the first downward
// crossing.
template <int D>
inline double pair_time_accelerated(const Vec<D>& dr, const Vec<D>& dv, const Vec<D>& acc, double S,
                                    double horizon) {
  const double c4 = 0.25 * acc.squaredNorm(), c3 = dv.dot(acc), c2 = dv.squaredNorm() + dr.dot(acc),
               c1 = 2.0 * dr.dot(dv), c0 = dr.squaredNorm() - S * S;
  auto f = [&](double t) { return (((c4 * t + c3) * t + c2) * t + c1) * t + c0; };
  auto df = [&](double t) { return ((4.0 * c4 * t + 3.0 * c3) * t + 2.0 * c2) * t + c1; };
  if (c0 <= 0.0 && (c1 < 0.0 || (c1 == 0.0 && c2 < 0.0))) return 0.0;
  auto bisect = [](auto&& g, double a, double b) {  // g(a) and g(b) of opposite signs
    const bool up = g(a) < 0.0;
    for (int k = 0; k < 200 && b - a > 1e-16 * b; ++k) {
      const double m = 0.5 * (a + b);
      ((g(m) < 0.0) == up ? a : b) = m;
    }
    return b;
  };
  // Monotone pieces of f': split at the roots of f'' = 12 c4 t^2 + 6 c3 t + 2 c2.
  double cuts[8] = {0.0};
  int nc = 1;
  const double qa = 12.0 * c4, qb = 6.0 * c3, qc = 2.0 * c2, disc = qb * qb - 4.0 * qa * qc;
  if (qa != 0.0 && disc > 0.0) {
    const double q = -0.5 * (qb + std::copysign(std::sqrt(disc), qb));
    double r1 = q / qa, r2 = q != 0.0 ? qc / q : r1;
    if (r1 > r2) std::swap(r1, r2);
    for (double r : {r1, r2})
      if (r > 0.0 && r < horizon) cuts[nc++] = r;
  }
  cuts[nc++] = horizon;
  // Critical points of f: sign changes of f' on those pieces.
  double pts[8] = {0.0};
  int np = 1;
  for (int k = 0; k + 1 < nc; ++k) {
    if ((df(cuts[k]) < 0.0) != (df(cuts[k + 1]) < 0.0))
      pts[np++] = bisect(df, cuts[k], cuts[k + 1]);
  }
  pts[np++] = horizon;
  for (int k = 0; k + 1 < np; ++k) {
    const double a = pts[k], b = pts[k + 1];
    if (f(a) > 0.0 && f(b) <= 0.0) return bisect(f, a, b);
    if (f(a) <= 0.0 && a > 0.0 && f(b) < f(a)) return a;  // inside and turning back: the apex
  }
  return kNever;
}

// Face of axis a: plane at 0 (side 0) or L (side 1). x, v: the grain's coordinate and velocity
// along a; acc its acceleration; rho its radius and rho_dot the growth of the radius.
inline Exit face_time(int side, double x, double v, double acc, double L, double rho,
                      double rho_dot) {
  if (side == 0) return exit_time(0.5 * acc, v - rho_dot, x - rho);
  return exit_time(-0.5 * acc, -v - rho_dot, L - x - rho);
}

// First exit from [c - h, c + h] along one axis.
inline double cube_exit_time(double x, double v, double acc, double c, double h) {
  const double up = exit_time(-0.5 * acc, -v, c + h - x).t;
  const double down = exit_time(0.5 * acc, v, x - (c - h)).t;
  return up < down ? up : down;
}

}  // namespace chute
