// Engine set-up and global events: construction, clock rebase (all grains brought to the
// present, times shifted to 0, cubes and lists rebuilt, every event predicted afresh), the image
// of a rebased engine and the engine resumed from one, output.
#pragma once
#include "core/engine.hpp"

namespace chute {

template <int D, Mode M>
Engine<D, M>::Engine(const World<D>& w, const State<D>& s) : w_(w), n_(s.size()) {
  g_.resize(n_);
  mass_ = s.mass;
  last_.assign(n_, -1e300);
  rest_since_.assign(n_, 0.0);
  count_.assign(n_, 0);
  resting_.assign(n_, 0);
  near_.assign(n_, 0);
  ev_.assign(n_, Event{});
  id_.resize(n_);
  for (int i = 0; i < n_; ++i) id_[i] = i;
  scale0_ = kGrowth ? w.scale : 1.0;
  for (int i = 0; i < n_; ++i) {
    g_[i].r = s.r[i];
    g_[i].v = s.v[i];
    g_[i].t = 0.0;
    g_[i].R = kGrowth ? s.radius[i] / w.scale : s.radius[i];
    rmax_ = std::max(rmax_, g_[i].R);
    if (!s.waiting.empty() && s.waiting[i]) {
      resting_[i] = kWaiting;
      ++n_waiting_;
    }
  }
  counters.waiting_max = n_waiting_;
  for (std::size_t f = 0; f < w_.faces.size(); ++f)
    if (w_.faces[f].kind == WallKind::sieve) sieve_ = static_cast<int>(f);
  for (const Face& f : w_.faces)
    if (f.kind == WallKind::lossy && f.axis == 1)
      throw std::runtime_error("a lossy face must be a side face (x or z)");
  cal_.reset(n_);
  nb_.setup(w_.L, w_.inv_period, w_.h, rmax_ * std::max(1.0, scale0_), n_);
  rebase(0.0);
}

template <int D, Mode M>
Engine<D, M>::Engine(const World<D>& w, const EngineImage<D>& im) requires(M != Mode::growth)
    : w_(w), n_(im.size()) {
  g_.resize(n_);
  for (int i = 0; i < n_; ++i) {
    g_[i].r = im.r[i];
    g_[i].v = im.v[i];
    g_[i].t = 0.0;
    g_[i].R = im.R[i];
    rmax_ = std::max(rmax_, g_[i].R);
  }
  mass_ = im.mass;
  last_ = im.last;
  rest_since_ = im.rest_since;
  id_ = im.id;
  count_ = im.count;
  resting_ = im.resting;
  for (std::size_t f = 0; f < w_.faces.size(); ++f)
    if (w_.faces[f].kind == WallKind::sieve) sieve_ = static_cast<int>(f);
  n_waiting_ = static_cast<int>(std::count(resting_.begin(), resting_.end(), kWaiting));
  near_.assign(n_, 0);
  ev_.assign(n_, Event{});
  origin_ = t_start_ = im.origin;
  stuck_check_time_ = im.stuck_check_time;
  counters = im.counters;
  last_progress_events_ = counters.events;
  tally = im.tally;
  t_rebase_ = w_.rebase_every;
  cal_.reset(n_);
  nb_.setup(w_.L, w_.inv_period, w_.h, rmax_, n_);
  resync(false);
}

template <int D, Mode M>
EngineImage<D> Engine<D, M>::image() const {
  EngineImage<D> im;
  im.r.resize(n_);
  im.v.resize(n_);
  im.R.resize(n_);
  for (int i = 0; i < n_; ++i) {
    im.r[i] = g_[i].r;
    im.v[i] = g_[i].v;
    im.R[i] = g_[i].R;
  }
  im.mass = mass_;
  im.last = last_;
  im.rest_since = rest_since_;
  im.id = id_;
  im.count = count_;
  im.resting = resting_;
  im.origin = origin_;
  im.stuck_check_time = stuck_check_time_;
  im.counters = counters;
  im.tally = tally;
  return im;
}

template <int D, Mode M>
void Engine<D, M>::place_cube(int i) {
  const Vec<D>& r = g_[i].r;
  const double pad = g_[i].R * pad_scale();
  nb_.place(i, r, pad);
  std::uint8_t mask = 0;
  for (std::size_t f = 0; f < w_.faces.size(); ++f) {
    const Face& F = w_.faces[f];
    const double x = r[F.axis];
    const bool reach = F.side == 0 ? x - w_.h - pad <= 0.0 : x + w_.h + pad >= w_.L[F.axis];
    if (reach) mask |= static_cast<std::uint8_t>(1u << f);
  }
  near_[i] = mask;
}

template <int D, Mode M>
void Engine<D, M>::rebase(double t) {
  now_ = t;
  for (int i = 0; i < n_; ++i)
    if (resting_[i] != kWaiting) advance_grain(i);
  origin_ += t;
  scale0_ = scale_at(t);
  for (int i = 0; i < n_; ++i) {
    g_[i].t = 0.0;
    last_[i] -= t;
    rest_since_[i] -= t;
  }
  now_ = 0.0;
  if constexpr (kGrowth) {
    thermostat();
    t_rebase_ = std::min(w_.rebase_every, 0.01 / w_.gamma);
  } else {
    t_rebase_ = w_.rebase_every;
  }
  for (int i = 0; i < n_; ++i) wrap(g_[i].r);
  sort_by_cell();
  resync(true);
  ++counters.rebases;
  if (on_rebase_) on_rebase_();
}

// Cubes, neighbour lists and events from scratch. A resumed image is wrapped already and is not
// wrapped again: wrapping is not idempotent to the last bit near a periodic face. Grains in the
// waiting line stay out of the grid and try to enter one retry interval later.
template <int D, Mode M>
void Engine<D, M>::resync(bool wrap_first) {
  nb_.clear();
  for (int i = 0; i < n_; ++i) {
    if (wrap_first) wrap(g_[i].r);
    if (resting_[i] != kWaiting) place_cube(i);
  }
  nb_.rebuild_all(n_);
  for (int i = 0; i < n_; ++i) {
    if (resting_[i] == kWaiting) {
      near_[i] = 0;
      cal_.update(i, kNever);
    } else {
      predict(i);
    }
  }
  order_line();
  if (!line_.empty()) schedule_entry(line_.front());
}

// Storage order follows the cell grid, so a grain's neighbours sit nearby in memory (counting
// sort by cell; stable, so the order is a pure function of the state). Identities move along.
template <int D, Mode M>
void Engine<D, M>::sort_by_cell() {
  std::vector<int> start(nb_.cell_count() + 1, 0), order(n_);
  std::vector<int> key(n_);
  for (int i = 0; i < n_; ++i) ++start[(key[i] = nb_.cell_index(g_[i].r)) + 1];
  for (int c = 0; c < nb_.cell_count(); ++c) start[c + 1] += start[c];
  for (int i = 0; i < n_; ++i) order[start[key[i]]++] = i;
  auto permute = [&](auto& v) {
    auto old = v;
    for (int k = 0; k < n_; ++k) v[k] = old[order[k]];
  };
  permute(g_);
  permute(mass_);
  permute(last_);
  permute(count_);
  permute(resting_);
  permute(rest_since_);
  permute(id_);
}

// Growth pumps energy in; rescale to the preparation temperature at each rebase.
template <int D, Mode M>
void Engine<D, M>::thermostat() {
  double e = 0.0;
  for (int i = 0; i < n_; ++i) e += mass_[i] * g_[i].v.squaredNorm();
  const double kT = e / (D * std::max(n_, 1));
  if (kT <= 0.0) return;
  const double f = std::sqrt(w_.temperature / kT);
  for (int i = 0; i < n_; ++i) g_[i].v *= f;
}

template <int D, Mode M>
State<D> Engine<D, M>::state() const {
  State<D> s;
  s.r.resize(n_);
  s.v.resize(n_);
  s.radius.resize(n_);
  s.mass.resize(n_);
  if (n_waiting_ > 0) s.waiting.assign(n_, 0);
  const double sc = scale_at(now_);
  for (int i = 0; i < n_; ++i) {
    const int id = id_[i];
    if (resting_[i] == kWaiting) {
      s.r[id] = g_[i].r;
      s.v[id] = g_[i].v;
    } else {
      pos_at(i, s.r[id], s.v[id]);
    }
    for (int a = 0; a < D; ++a)
      if (w_.inv_period[a] != 0.0)
        s.r[id][a] -= w_.L[a] * std::floor(s.r[id][a] * w_.inv_period[a]);
    s.radius[id] = g_[i].R * sc;
    s.mass[id] = mass_[i];
    if (resting_[i] == kWaiting) s.waiting[id] = 1;
  }
  return s;
}

template <int D, Mode M>
void Engine<D, M>::report_progress() {
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
  if (wall - last_progress_wall_ < progress_every_) return;
  const double rate = (counters.events - last_progress_events_) / (wall - last_progress_wall_);
  const double t = time(), frac = t_total_ > 0.0 ? t / t_total_ : 0.0;
  const double eta = t > t_start_ ? wall * (t_total_ - t) / (t - t_start_) : 0.0;
  std::fprintf(stderr, "t = %.4g / %.4g (%.1f%%), %.3g events/s, ETA %.0f s\n", t, t_total_,
               100.0 * frac, rate, eta);
  last_progress_wall_ = wall;
  last_progress_events_ = counters.events;
}

template <int D, Mode M>
void Engine<D, M>::run_until(double t_abs) {
  while (true) {
    const double t_stop = t_abs - origin_;
    const int i = cal_.top();
    const double t = cal_.time(i);
    if (t >= t_rebase_ && t_rebase_ < t_stop) {
      rebase(t_rebase_);
      continue;
    }
    if (t >= t_stop) break;
    now_ = t;
    const Event e = ev_[i];
    switch (e.kind) {
      case kPair:
        if (count_[e.partner] != e.partner_count) {
          ++counters.stale;
          advance_grain(i);
          predict(i);
          continue;
        }
        collide(i, e.partner);
        break;
      case kFace:
        hit_face(i, e.partner, false);
        break;
      case kApex:
        hit_face(i, e.partner, true);
        break;
      case kCube:
        exit_cube(i);
        break;
      case kEnter:
        serve_line();
        break;
    }
    if ((++counters.events & 0xFFFF) == 0) {
      if (progress_every_ > 0.0) report_progress();
      if (on_tick_) on_tick_();
      if ((counters.events & 0x3FFFFF) == 0) {  // every 2^22 events: is time still advancing?
        const double t_now = time();
        if ((t_now - stuck_check_time_) * kCollapseRate * n_ < 0x400000)
          throw InvariantError("simulated time is not advancing at t = " + std::to_string(t_now) +
                               " (more than 1e7 events per grain per time unit: inelastic "
                               "collapse): switch on or raise the rest rule ([gravity] "
                               "sleep_speed) or enable the TC "
                               "model ([restitution] tc)");
        stuck_check_time_ = t_now;
      }
    }
  }
  now_ = t_abs - origin_;
  for (int k = 0; k < n_; ++k) {
    if (resting_[k] == kWaiting) continue;
    advance_grain(k);
    if (resting(k)) tally_rest(k);  // kOnFloor or kAsleep: the floor carries them
  }
}

}  // namespace chute
