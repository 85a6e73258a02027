// The grain events: prediction, a pair collision (paper Eq. 1), a face hit (reflect, lossy, sieve,
// floor rest), a neighbour-cube exit, and an entry from the sieve's waiting line. Each leaves the
// grains it touched predicted anew.
#pragma once
#include "core/engine.hpp"

namespace chute {

template <int D, Mode M>
void Engine<D, M>::predict(int i) {
  const Grain<D>& p = g_[i];
  if (asleep(i)) {  // a sleeper waits: the grains that move find it
    ev_[i] = Event{};
    cal_.update(i, kNever);
    return;
  }
  const double ay = acc_y(i);
  Event e;
  double best = kNever;
  for (int a = 0; a < D; ++a) {
    const double t = cube_exit_time(p.r[a], p.v[a], a == 1 ? ay : 0.0, nb_.centre(i)[a], w_.h);
    best = t < best ? t : best;
  }
  const double s_now = scale_at(now_), rho_dot = kGrowth ? w_.gamma * p.R : 0.0;
  for (std::uint8_t mask = near_[i]; mask; mask &= mask - 1) {
    const int f = __builtin_ctz(mask);
    const Face& F = w_.faces[f];
    if (resting(i) && F.axis == 1 && F.side == 0) continue;
    const Exit x = face_time(F.side, p.r[F.axis], p.v[F.axis], F.axis == 1 ? ay : 0.0, w_.L[F.axis],
                             p.R * s_now, rho_dot);
    if (x.t < best) {
      best = x.t;
      e.kind = x.apex ? kApex : kFace;
      e.partner = f;
    }
  }
  for (const std::int32_t* it = nb_.begin(i); it != nb_.end(i); ++it) {
    const int k = Neighbours<D>::partner(*it);
    Vec<D> rk, vk;
    pos_at(k, rk, vk);
    const Vec<D> dr = rk - p.r + nb_.offset(*it), dv = vk - p.v;
    const double S = p.R + g_[k].R;
    double t;
    if (kGravity && resting(i) != resting(k)) {
      Vec<D> acc = Vec<D>::Zero();
      acc[1] = resting_[i] ? -w_.g : w_.g;
      if (best > kRestHorizon) {  // look ahead a bounded time; predict again at its end
        best = kRestHorizon;
        e.kind = kCube;
        e.partner = -1;
      }
      t = pair_time_accelerated<D>(dr, dv, acc, S, best);
    } else {
      t = pair_time<D>(dr, dv, S, s_now, kGrowth ? w_.gamma : 0.0);
    }
    if (t < best) {
      best = t;
      e.kind = kPair;
      e.partner = k;
      e.partner_count = count_[k];
    }
  }
  ev_[i] = e;
  cal_.update(i, now_ + best);
}

template <int D, Mode M>
void Engine<D, M>::check_overlap(int i, int j, double overlap) {
  if (overlap > counters.max_overlap) counters.max_overlap = overlap;
  if (overlap > 0.0) ++counters.overlapping;
  if (overlap > w_.overlap_tolerance)
    throw InvariantError("grains " + std::to_string(id_[i]) + " and " + std::to_string(id_[j]) +
                         " overlap by " + std::to_string(overlap) +
                         " a at t = " + std::to_string(time()));
}

template <int D, Mode M>
void Engine<D, M>::collide(int i, int j) {
  if constexpr (kGravity) {
    if (asleep(j)) return meet_sleeper(i, j);
    if (asleep(i)) return meet_sleeper(j, i);
  }
  advance_grain(i);
  advance_grain(j);
  Grain<D>&a = g_[i], &b = g_[j];
  const Vec<D> dr = nb_.image(b.r - a.r);
  const double dist = dr.norm(), s_now = scale_at(now_);
  const double S = (a.R + b.R) * s_now;
  check_overlap(i, j, S - dist);
  const Vec<D> q = dr / dist;
  const double u = (a.v - b.v).dot(q);  // approach speed v_n
  const double u_eff = u + (kGrowth ? w_.gamma * (a.R + b.R) : 0.0);
  double mu = kGrowth ? 1.0 : w_.law(u);
  if (w_.tc > 0.0 && (now_ - last_[i] < w_.tc || now_ - last_[j] < w_.tc)) {
    mu = 1.0;
    ++counters.tc_elastic;
  }
  double J = 0.0;
  if (u_eff > 0.0) {
    const double mi = mass_[i], mj = mass_[j];
    J = (1.0 + mu) * mi * mj / (mi + mj) * u_eff;  // Eq. 1: |J|
    a.v -= (J / mi) * q;
    b.v += (J / mj) * q;
  } else {
    ++counters.grazing;
  }
  if constexpr (kGravity) {
    for (int k : {i, j})
      if (resting_[k] == kOnFloor) {
        tally_rest(k);
        resting_[k] = kInPlay;
      }
  }
  last_[i] = last_[j] = now_;
  ++count_[i];
  ++count_[j];
  ++counters.collisions;
  if (!pair_sinks_.empty()) {
    const Vec<D> rj = a.r + dr;
    const PairHit hit{time(),     id_[i],    id_[j],      J,          q.data(),
                      a.r.data(), rj.data(), a.R * s_now, b.R * s_now};
    for (EventSink* s : pair_sinks_) s->pair(hit);
  }
  if constexpr (kGravity) {
    try_sleep(i);
    try_sleep(j);
  }
  predict(i);
  predict(j);
}

template <int D, Mode M>
void Engine<D, M>::hit_face(int i, int f, bool apex) {
  advance_grain(i);
  const Face& F = w_.faces[f];
  Grain<D>& p = g_[i];
  const int a = F.axis;
  const double rho = p.R * scale_at(now_), rho_dot = kGrowth ? w_.gamma * p.R : 0.0;
  const Vec<D> before = p.v;
  p.r[a] = F.side == 0 ? rho : w_.L[a] - rho;  // on the surface exactly: no drift of round-off
  if (apex) {  // it was inside the face by round-off and turned back there
    p.v[a] = 0.0;
    ++counters.apexes;
  }
  FaceTally& tal = tally[2 * a + F.side];
  ++count_[i];
  if (F.kind == WallKind::sieve && uniform(w_.seed, Stream::sieve, id_[i], count_[i]) >= F.p) {
    if (!face_sinks_.empty()) {
      const Vec<D> zero = Vec<D>::Zero();
      const FaceHit hit{time(), id_[i], 2 * a + F.side, true, zero.data(), p.r.data()};
      for (EventSink* s : face_sinks_) s->face(hit);
    }
    transmit(i, F);
    return;
  }
  const double vn = F.side == 0 ? -p.v[a] : p.v[a];
  const double mu = kGrowth ? 1.0 : F.law(vn);
  const double v_out = mu * std::max(vn + rho_dot, 0.0) + rho_dot;
  p.v[a] = F.side == 0 ? v_out : -v_out;
  if (F.kind == WallKind::lossy) p.v[1] *= 1.0 - F.loss;
  if (kGravity && a == 1 && F.side == 0 && v_out <= F.rest_speed) {
    resting_[i] = kOnFloor;
    rest_since_[i] = now_;
    p.v[1] = 0.0;
    p.r[1] = rho;
    ++tal.rests;
    ++counters.rests;
  }
  const Vec<D> dp = mass_[i] * (before - p.v);
  for (int k = 0; k < D; ++k) tal.momentum[k] += dp[k];
  ++tal.hits;
  ++counters.face_hits;
  if (!face_sinks_.empty()) {
    const FaceHit hit{time(), id_[i], 2 * a + F.side, false, dp.data(), p.r.data()};
    for (EventSink* s : face_sinks_) s->face(hit);
  }
  if constexpr (kGravity) try_sleep(i);
  predict(i);
}

template <int D, Mode M>
void Engine<D, M>::exit_cube(int i) {
  advance_grain(i);
  recentre(i);
  nb_.rebuild(i);
  ++counters.cube_exits;
  predict(i);
}

// Sieve transmission: the grain leaves the box for the end of the waiting line, keeping its
// velocity; its entry spot is its own x (and z) just below the lid. Nothing is ever reflected in
// its place, so the reflected fraction of bottom arrivals is the sieve's p.
template <int D, Mode M>
void Engine<D, M>::transmit(int i, const Face& F) {
  Grain<D>& p = g_[i];
  ++tally[2].transmitted;
  if (F.drop > 0.0) {  // as if it had fallen `drop` more: v_y -> -sqrt(v_y^2 + 2 g drop)
    const double vy = -std::sqrt(p.v[1] * p.v[1] + 2.0 * w_.g * F.drop);
    counters.feed_momentum += mass_[i] * (vy - p.v[1]);
    p.v[1] = vy;
  }
  nb_.remove(i);
  near_[i] = 0;
  p.r[1] = w_.L[1] - p.R;
  p.t = now_;
  resting_[i] = kWaiting;
  rest_since_[i] = now_;
  ++n_waiting_;
  counters.waiting_max = std::max<long long>(counters.waiting_max, n_waiting_);
  cal_.update(i, kNever);
  line_.push_back(i);
  if (line_.size() == 1) serve_line();
}

// The head of the line enters if it can, then the next, and so on; the first that cannot is
// tried again after w_.entry_retry (the only event the line has).
template <int D, Mode M>
void Engine<D, M>::serve_line() {
  while (!line_.empty() && enter(line_.front())) line_.pop_front();
  if (!line_.empty()) schedule_entry(line_.front());
}

// Storage indices change at every rebase (sort_by_cell): the line is rebuilt in the order the
// grains joined it (time of transmission, then identity), which is also how a resumed engine finds
// it.
template <int D, Mode M>
void Engine<D, M>::order_line() {
  line_.clear();
  for (int i = 0; i < n_; ++i)
    if (resting_[i] == kWaiting) line_.push_back(i);
  std::sort(line_.begin(), line_.end(), [&](int a, int b) {
    return rest_since_[a] != rest_since_[b] ? rest_since_[a] < rest_since_[b] : id_[a] < id_[b];
  });
}

// An entry attempt: in each layer from just below the lid down to F.entry_depth (layers one
// largest diameter apart), the grain's own spot (x, and z in 3D) first, then 15 random spots; it
// takes the first spot where it overlaps no grain in the box, keeping its velocity.
template <int D, Mode M>
bool Engine<D, M>::enter(int i) {
  Grain<D>& p = g_[i];
  const double rho = p.R;
  const Face& F = w_.faces[sieve_];
  const double depth = std::min(F.entry_depth, w_.L[1] - 2.0 * rho);  // never below the floor
  const int layers = 1 + static_cast<int>(depth / (2.0 * rmax_));
  ++count_[i];  // a fresh set of random spots at every attempt
  const Vec<D> own = p.r;
  for (int attempt = 0; attempt < 16 * layers; ++attempt) {
    Vec<D> c = own;
    c[1] = w_.L[1] - rho - 2.0 * rmax_ * (attempt / 16);
    if (attempt % 16 > 0)
      for (int a = 0; a < D; ++a) {
        if (a == 1) continue;
        const double u = uniform(w_.seed, Stream::reentry, id_[i],
                                 (std::uint64_t{count_[i]} << 16) + 4 * attempt + a);
        c[a] = w_.inv_period[a] != 0.0 ? u * w_.L[a] : rho + u * (w_.L[a] - 2.0 * rho);
      }
    bool free = true;
    nb_.for_cells_around(c, [&](int k) {
      if (!free) return;
      Vec<D> rk, vk;
      pos_at(k, rk, vk);
      const double s = rho + g_[k].R;
      free = nb_.image(rk - c).squaredNorm() >= s * s;
    });
    if (free) {
      p.r = c;
      p.t = now_;
      resting_[i] = kInPlay;
      counters.waiting_time += now_ - rest_since_[i];
      counters.waiting_mass_time += mass_[i] * (now_ - rest_since_[i]);
      --n_waiting_;
      ++counters.reentries;
      place_cube(i);
      nb_.rebuild(i);
      predict(i);
      return true;
    }
  }
  ++counters.entry_retries;
  return false;
}

template <int D, Mode M>
double Engine<D, M>::waiting_integral(bool by_mass) const {
  double s = by_mass ? counters.waiting_mass_time : counters.waiting_time;
  for (int i = 0; i < n_; ++i)
    if (resting_[i] == kWaiting) s += (by_mass ? mass_[i] : 1.0) * (now_ - rest_since_[i]);
  return s;
}

}  // namespace chute
