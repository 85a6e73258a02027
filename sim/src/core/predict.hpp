// Event times from one state at time `now`: pairs (relative motion is linear when both grains
// feel gravity), faces and neighbour-cube exits (parabolas). All through exit_time().
#pragma once
#include <cmath>

#include "core/roots.hpp"
#include "core/vec.hpp"

namespace chute {

// Pair of radii sum s(t) = S (s0 + gamma t) (gamma = 0 outside preparation).
// f(t) = |dr + dv t|^2 - s(t)^2. Receding pairs (dr.dv >= 0 with no growth) never collide.
template <int D>
inline double pair_time(const Vec<D>& dr, const Vec<D>& dv, double S, double s0, double gamma) {
  const double b = dr.dot(dv);
  if (gamma == 0.0) {
    if (b >= 0.0) return kNever;
    return exit_time(dv.squaredNorm(), 2.0 * b, dr.squaredNorm() - S * S).t;
  }
  const double Ss = S * s0, Sg = S * gamma;
  return exit_time(dv.squaredNorm() - Sg * Sg, 2.0 * (b - Ss * Sg), dr.squaredNorm() - Ss * Ss).t;
}

// A pair in which exactly one grain rests on the floor: relative acceleration acc, so
// |dr(t)| - S is not a quadratic. Conservative advancement within the horizon: each step
// moves by the current gap over a bound on the approach speed, so it never steps past contact.
template <int D>
inline double pair_time_accelerated(const Vec<D>& dr, const Vec<D>& dv, const Vec<D>& acc, double S,
                                    double horizon) {
  if (dr.squaredNorm() <= S * S) return dr.dot(dv) < 0.0 ? 0.0 : kNever;
  const double vmax = dv.norm() + acc.norm() * horizon;
  if (vmax == 0.0) return kNever;
  double t = 0.0;
  for (int it = 0; it < 100000; ++it) {
    const Vec<D> d = dr + dv * t + 0.5 * acc * t * t;
    const double gap = d.norm() - S;
    if (gap <= 1e-13 * S) return t;
    t += gap / vmax;
    if (t > horizon) return kNever;
  }
  return t;
}

// Face of axis a: plane at 0 (side 0) or L (side 1). x, v: the grain's coordinate and velocity
// along a; acc its acceleration; rho its radius and rho_dot the growth of the radius.
inline Exit face_time(int side, double x, double v, double acc, double L, double rho, double rho_dot) {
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
