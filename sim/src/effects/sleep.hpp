// The rest rule of grains on grains (docs/model.md, "Rest rules"): a settling pile would otherwise
// collide ever more often (inelastic collapse). Under gravity, with v_s = World::sleep_speed > 0
// and v_w = World::wake_speed >= v_s:
//   - a grain falls asleep (v = 0, no gravity, no events) when, after any collision or face hit,
//     its speed is at most v_s and it touches the floor (not a sieve with p < 1: there it keeps
//     bouncing, and each hit passes it with probability 1 - p; not a side face, which would
//     freeze a slow column against the walls) or a sleeper (to within v_s^2 / g, twice the height
//     a bounce at v_s rises): below v_s, contact with the pile holds a grain as friction would;
//     and when it meets a sleeper at an approach speed v_n <= v_s, whatever its tangential speed
//     (a grain landing gently on the pile stays; it cannot slide on it, which would take ever
//     more, ever smaller bounces);
//   - a sleeper is an obstacle of infinite mass: a grain approaching it at v_s < v_n <= v_w
//     bounces off it with mu(v_n) (paper Eq. 2), J = (1 + mu) m v_n;
//   - an approach faster than v_w wakes the sleeper and every sleeper it holds up (in contact,
//     centre above, recursively); the collision is then an ordinary one (Eq. 1).
// The bottom face carries a sleeper's weight (m g per unit time), as it carries the whole weight of
// a static frictionless packing between vertical faces, and the momentum the pile takes from
// impacts and from grains falling asleep (book_to_faces).
#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/kernel.hpp"

namespace chute {

class Sleep {
 public:
  template <int D>
  explicit Sleep(const World<D>& w) : vs_(w.sleep_speed), vw_(w.wake_speed), g_(w.g) {}

  template <class L>
  bool pair(L& e, int i, int j) {
    if (e.asleep(j)) return meet(e, i, j), true;
    if (e.asleep(i)) return meet(e, j, i), true;
    return false;
  }
  template <int D, Mode M>
  void after(Kernel<D, M>& k, int i) {
    try_sleep(k, i);
  }

 private:
  // i in play (or on the floor) meets sleeper k.
  template <class L>
  void meet(L& e, int i, int k) {
    using V = typename L::Vector;
    e.advance_grain(i);
    auto& a = e.grains[i];
    const V dr = e.nb.image(e.grains[k].r - a.r);
    const double dist = dr.norm();
    e.check_overlap(i, k, a.R + e.grains[k].R - dist);
    const V q = dr / dist;
    const double u = a.v.dot(q);  // approach speed v_n (the sleeper is still)
    if (u > vw_) {
      wake(e, k);
      return e.collide(i, k);
    }
    const double mu = e.restitution(i, k, u);
    if (u <= 0.0) ++e.counters.grazing;
    const double J = (1.0 + mu) * e.mass[i] * std::max(u, 0.0);  // Eq. 1 with m_k -> infinity
    a.v -= (J / e.mass[i]) * q;
    book_to_faces(e, V(J * q));
    e.contact(i, k);
    ++e.count[i];
    ++e.counters.collisions;
    ++e.counters.sleeper_hits;
    if (!e.pair_sinks.empty()) {
      const V rk = a.r + dr;
      e.report(PairHit{e.time(), e.id[i], e.id[k], J, q.data(), a.r.data(), rk.data(), a.R,
                       e.grains[k].R});
    }
    if (u <= vs_) {
      ++e.counters.landings;
      fall_asleep(e, i);
    } else {
      try_sleep(e, i);
    }
    e.predict(i);
  }

  template <int D, Mode M>
  void try_sleep(Kernel<D, M>& k, int i) {
    const Grain<D>& p = k.grains[i];
    const double vs2 = vs_ * vs_;
    if (p.v.squaredNorm() > vs2 || k.status[i] == Kernel<D, M>::kAsleep) return;
    const double gap = vs2 / g_;
    bool touch = false;
    for (std::uint8_t mask = k.near[i]; mask && !touch; mask &= mask - 1) {
      const Face& F = k.w.faces[__builtin_ctz(mask)];
      if (F.axis != 1 || F.side != 0 || (F.kind == WallKind::sieve && F.p < 1.0)) continue;
      touch = p.r[1] - p.R <= gap;  // on the floor
    }
    for (const std::int32_t* it = k.nb.begin(i); it != k.nb.end(i) && !touch; ++it) {
      const int m = Neighbours<D>::partner(*it);
      const double S = p.R + k.grains[m].R + gap;
      touch = k.asleep(m) && (k.grains[m].r - p.r + k.nb.offset(*it)).squaredNorm() <= S * S;
    }
    if (touch) fall_asleep(k, i);
  }

  // v = 0 where it stands. A sleeper predicts nothing, so its neighbours in play, whose events
  // were predicted against it moving, predict again now (count makes their events with it stale).
  template <int D, Mode M>
  void fall_asleep(Kernel<D, M>& k, int i) {
    if (k.status[i] == Kernel<D, M>::kOnFloor) k.tally_rest(i);
    book_to_faces(k, Vec<D>(k.mass[i] * k.grains[i].v));
    k.status[i] = Kernel<D, M>::kAsleep;
    k.rest_since[i] = k.now;
    k.grains[i].v = Vec<D>::Zero();
    k.grains[i].t = k.now;
    ++k.count[i];
    ++k.counters.sleeps;
    for (const std::int32_t* it = k.nb.begin(i); it != k.nb.end(i); ++it) {
      const int m = Neighbours<D>::partner(*it);
      if (k.asleep(m)) continue;
      k.advance_grain(m);
      k.predict(m);
    }
  }

  // Wakes s0 and the sleepers it holds up: in contact (to within the gap v_s^2 / g) and with the
  // centre above that of the grain woken below it. s0 predicts again in the caller.
  template <int D, Mode M>
  void wake(Kernel<D, M>& k, int s0) {
    woken_.assign(1, s0);
    const double gap = vs_ * vs_ / g_;
    for (std::size_t n = 0; n < woken_.size(); ++n) {
      const int s = woken_[n];
      if (!k.asleep(s)) continue;  // listed twice: held up by two woken grains
      k.tally_rest(s);
      k.status[s] = Kernel<D, M>::kInPlay;
      k.grains[s].t = k.now;
      ++k.count[s];
      ++k.counters.wakes;
      for (const std::int32_t* it = k.nb.begin(s); it != k.nb.end(s); ++it) {
        const int m = Neighbours<D>::partner(*it);
        if (!k.asleep(m) || k.grains[m].r[1] <= k.grains[s].r[1]) continue;
        const double S = k.grains[s].R + k.grains[m].R + gap;
        if ((k.grains[m].r - k.grains[s].r + k.nb.offset(*it)).squaredNorm() <= S * S)
          woken_.push_back(m);
      }
    }
    for (std::size_t n = 1; n < woken_.size(); ++n) k.predict(woken_[n]);
  }

  // Momentum dp taken by the sleeping pile: along y by the bottom face, along a walled x or z axis
  // by the face it points to; along a periodic axis no face holds it and it is not booked.
  template <int D, Mode M>
  static void book_to_faces(Kernel<D, M>& k, const Vec<D>& dp) {
    k.tally[2].momentum[1] += dp[1];
    for (int a = 0; a < D; ++a)
      if (a != 1 && k.w.inv_period[a] == 0.0)
        k.tally[2 * a + (dp[a] > 0.0 ? 1 : 0)].momentum[a] += dp[a];
  }

  double vs_, vw_, g_;
  std::vector<std::int32_t> woken_;  // scratch of wake()
};

}  // namespace chute
