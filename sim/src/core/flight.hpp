// Exact free flight: r(t) = r + v dt - (g/2) dt^2 e_y, v(t) = v - g dt e_y (g = 0: straight line).
// A grain resting on the floor feels no gravity (its weight is carried by the floor).
#pragma once
#include "core/vec.hpp"

namespace chute {

// The record the hot loop reads for every neighbour: one cache line in 3D.
template <int D>
struct alignas(64) Grain {
  Vec<D> r, v;     // position and velocity at local time t
  double t = 0.0;  // local time (grains are advanced lazily)
  double R = 1.0;  // radius (times the growth scale during preparation)
};

template <int D, bool kGravity>
inline void position_at(const Grain<D>& p, bool resting, double g, double now, Vec<D>& r,
                        Vec<D>& v) {
  const double dt = now - p.t;
  r = p.r + p.v * dt;
  v = p.v;
  if constexpr (kGravity) {
    if (!resting) {
      r[1] -= 0.5 * g * dt * dt;
      v[1] -= g * dt;
    }
  }
}

template <int D, bool kGravity>
inline void advance(Grain<D>& p, bool resting, double g, double now) {
  position_at<D, kGravity>(p, resting, g, now, p.r, p.v);
  p.t = now;
}

}  // namespace chute
