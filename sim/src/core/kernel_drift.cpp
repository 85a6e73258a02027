// Kernel: the drifting neighbour cubes (World::drift): the drift chosen as the median v_y, a new
// drift without a rebase, and the approach of a drifting cube to a y face.
#include <algorithm>
#include <vector>

#include "core/kernel.hpp"

namespace chute {

// The median y velocity of the grains in the box, resting ones at 0 (0 when none): the drift that
// leaves them slowest against their cubes (the median minimises the sum of |v_y - drift|); a pile
// mostly at rest gets 0, and its sleepers stay without events.
template <int D, Mode M>
double Kernel<D, M>::median_fall() const {
  std::vector<double> vy;
  for (int i = 0; i < n; ++i)
    if (status[i] != kWaiting) vy.push_back(resting(i) ? 0.0 : grains[i].v[1]);
  if (vy.empty()) return 0.0;
  auto mid = vy.begin() + static_cast<std::ptrdiff_t>(vy.size() / 2);
  std::nth_element(vy.begin(), mid, vy.end());
  return *mid;
}

template <int D, Mode M>
void Kernel<D, M>::redrift(double t) {
  now = t;
  struct Kept {
    int i;
    Event e;
    double t;
  };
  std::vector<Kept> kept;  // the effects' events (the sieve's next entry attempt)
  for (int i = 0; i < n; ++i) {
    if (status[i] != kWaiting) advance_grain(i);
    if (ev[i].kind == kEffect && cal.time(i) != kNever) kept.push_back({i, ev[i], cal.time(i)});
  }
  relist_all(true);
  for (const Kept& k : kept) {
    ev[k.i] = k.e;
    cal.update(k.i, k.t);
  }
  cal.retune(now);
}

// A drifting cube out of reach of a y face comes within reach of it when its edge,
// c_y + drift t -+ (h + pad), meets the face (reach_gap reaches 0): then it is placed again (a
// cube exit). place_cube() marks a y face near when the gap is below h: the grain is within h of
// the old cube's centre, so the new cube is near, and re-placings cannot chase the face for ever.
template <int D, Mode M>
double Kernel<D, M>::reach_gap(const Face& F, double c_y, double pad) const {
  return F.side == 0 ? c_y - w.h - pad : w.L[1] - (c_y + w.h + pad);
}

template <int D, Mode M>
double Kernel<D, M>::face_reach_time(int i, double c_y) const {
  double t = kNever;
  for (std::size_t f = 0; f < w.faces.size(); ++f) {
    const Face& F = w.faces[f];
    if (F.axis != 1 || (near[i] >> f & 1u)) continue;
    const double closing = F.side == 0 ? -drift : drift;
    if (closing > 0.0) t = std::min(t, reach_gap(F, c_y, grains[i].R * pad_scale()) / closing);
  }
  return t;
}

// Every Mode: predict() and place_cube() name these in every engine (they act with gravity only).
#define CHUTE_DRIFT_MEMBERS(D, M)                                             \
  template double Kernel<D, M>::reach_gap(const Face&, double, double) const; \
  template double Kernel<D, M>::face_reach_time(int, double) const;           \
  template void Kernel<D, M>::redrift(double);                                \
  template double Kernel<D, M>::median_fall() const;
CHUTE_DRIFT_MEMBERS(2, Mode::free)
CHUTE_DRIFT_MEMBERS(2, Mode::gravity)
CHUTE_DRIFT_MEMBERS(2, Mode::growth)
CHUTE_DRIFT_MEMBERS(3, Mode::free)
CHUTE_DRIFT_MEMBERS(3, Mode::gravity)
CHUTE_DRIFT_MEMBERS(3, Mode::growth)
#undef CHUTE_DRIFT_MEMBERS

}  // namespace chute
