// The rest rule of grains on grains (docs/model.md, "The rest rule"): a settling pile would
// otherwise collide ever more often (inelastic collapse). Under gravity, with
// v_s = World::sleep_speed > 0 and v_w = World::wake_speed >= v_s:
//   - a grain falls asleep (v = 0, no gravity, no events) when, after any collision or face hit,
//     its speed is at most v_s and it touches the floor (not a sieve with p < 1: there it keeps
//     bouncing, and each hit passes it with probability 1 - p; not a side face, which would
//     freeze a slow column against the walls) or a sleeper (to within v_s^2 / g, twice the height
//     a bounce at v_s rises): below v_s, contact with the pile holds a grain as friction would;
//     and when it meets a sleeper at an approach speed v_n <= v_s, whatever its tangential speed
//     (a grain landing gently on the pile stays; it cannot slide on it, which would take ever
//     more, ever smaller bounces);
//   - a sleeper is an obstacle of infinite mass: a grain approaching it at v_s < v_n <= v_w
//     bounces off it with mu(v_n) (paper Eq. 2);
//   - an approach faster than v_w wakes the sleeper and every sleeper it holds up (in contact,
//     centre above, recursively); the collision is then an ordinary one (Eq. 1).
// The bottom face carries a sleeper's weight (m g per unit time), as it carries the whole weight of
// a static frictionless packing between vertical faces, and the momentum the pile takes from
// impacts and from grains falling asleep (book_to_faces).
#pragma once
#include "core/engine.hpp"

namespace chute {

// i in play (or on the floor) meets sleeper k.
template <int D, Mode M>
void Engine<D, M>::meet_sleeper(int i, int k) {
  advance_grain(i);
  Grain<D>& a = g_[i];
  const Vec<D> dr = nb_.image(g_[k].r - a.r);
  const double dist = dr.norm();
  check_overlap(i, k, a.R + g_[k].R - dist);
  const Vec<D> q = dr / dist;
  const double u = a.v.dot(q);  // approach speed v_n (the sleeper is still)
  if (u > w_.wake_speed) {
    wake(k);
    return collide(i, k);
  }
  double mu = w_.law(u);
  if (w_.tc > 0.0 && (now_ - last_[i] < w_.tc || now_ - last_[k] < w_.tc)) {
    mu = 1.0;
    ++counters.tc_elastic;
  }
  if (u <= 0.0) ++counters.grazing;
  const double J = (1.0 + mu) * mass_[i] * std::max(u, 0.0);  // Eq. 1 with m_k -> infinity
  a.v -= (J / mass_[i]) * q;
  book_to_faces(J * q);
  if (resting_[i] == kOnFloor) {
    tally_rest(i);
    resting_[i] = kInPlay;
  }
  last_[i] = last_[k] = now_;
  ++count_[i];
  ++counters.collisions;
  ++counters.sleeper_hits;
  if (!pair_sinks_.empty()) {
    const Vec<D> rk = a.r + dr;
    const PairHit hit{time(), id_[i], id_[k], J, q.data(), a.r.data(), rk.data(), a.R, g_[k].R};
    for (EventSink* s : pair_sinks_) s->pair(hit);
  }
  if (u <= w_.sleep_speed) {
    ++counters.landings;
    fall_asleep(i);
  } else {
    try_sleep(i);
  }
  predict(i);
}

template <int D, Mode M>
bool Engine<D, M>::try_sleep(int i) {
  const Grain<D>& p = g_[i];
  const double vs2 = w_.sleep_speed * w_.sleep_speed;
  if (w_.sleep_speed == 0.0 || p.v.squaredNorm() > vs2 || resting_[i] == kAsleep) return false;
  const double gap = vs2 / w_.g;
  bool touch = false;
  for (std::uint8_t mask = near_[i]; mask && !touch; mask &= mask - 1) {
    const Face& F = w_.faces[__builtin_ctz(mask)];
    if (F.axis != 1 || F.side != 0 || (F.kind == WallKind::sieve && F.p < 1.0)) continue;
    touch = p.r[1] - p.R <= gap;  // on the floor
  }
  for (const std::int32_t* it = nb_.begin(i); it != nb_.end(i) && !touch; ++it) {
    const int m = Neighbours<D>::partner(*it);
    const double S = p.R + g_[m].R + gap;
    touch = asleep(m) && (g_[m].r - p.r + nb_.offset(*it)).squaredNorm() <= S * S;
  }
  if (touch) fall_asleep(i);
  return touch;
}

// v = 0 where it stands. A sleeper predicts nothing, so its neighbours in play, whose events were
// predicted against it moving, predict again now (count_ makes their events with it stale).
template <int D, Mode M>
void Engine<D, M>::fall_asleep(int i) {
  if (resting_[i] == kOnFloor) tally_rest(i);
  book_to_faces(mass_[i] * g_[i].v);
  resting_[i] = kAsleep;
  rest_since_[i] = now_;
  g_[i].v = Vec<D>::Zero();
  g_[i].t = now_;
  ++count_[i];
  ++counters.sleeps;
  for (const std::int32_t* it = nb_.begin(i); it != nb_.end(i); ++it) {
    const int m = Neighbours<D>::partner(*it);
    if (asleep(m)) continue;
    advance_grain(m);
    predict(m);
  }
}

// Wakes k and the sleepers it holds up: in contact (to within the gap v_s^2 / g) and with the
// centre above that of the grain woken below it.
template <int D, Mode M>
void Engine<D, M>::wake(int k) {
  woken_.assign(1, k);
  const double gap = w_.sleep_speed * w_.sleep_speed / w_.g;
  for (std::size_t n = 0; n < woken_.size(); ++n) {
    const int s = woken_[n];
    if (!asleep(s)) continue;  // listed twice: held up by two woken grains
    tally_rest(s);
    resting_[s] = kInPlay;
    g_[s].t = now_;
    ++count_[s];
    ++counters.wakes;
    for (const std::int32_t* it = nb_.begin(s); it != nb_.end(s); ++it) {
      const int m = Neighbours<D>::partner(*it);
      if (!asleep(m) || g_[m].r[1] <= g_[s].r[1]) continue;
      const double S = g_[s].R + g_[m].R + gap;
      if ((g_[m].r - g_[s].r + nb_.offset(*it)).squaredNorm() <= S * S) woken_.push_back(m);
    }
  }
  for (std::size_t n = 1; n < woken_.size(); ++n) predict(woken_[n]);  // k: by the caller
}

// Momentum dp taken by the sleeping pile: along y by the bottom face, along a walled x or z axis by
// the face it points to; along a periodic axis no face holds it and it is not booked.
template <int D, Mode M>
void Engine<D, M>::book_to_faces(const Vec<D>& dp) {
  tally[2].momentum[1] += dp[1];
  for (int a = 0; a < D; ++a)
    if (a != 1 && w_.inv_period[a] == 0.0)
      tally[2 * a + (dp[a] > 0.0 ? 1 : 0)].momentum[a] += dp[a];
}

}  // namespace chute
