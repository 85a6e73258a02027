// Kernel: construction, prediction, cube exits, clock rebase (all grains brought to the present,
// times shifted to 0, cubes and lists rebuilt, every event predicted afresh), the state and the
// image of a rebased engine. The drift of the cubes: core/kernel_drift.cpp.
#include "core/kernel.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "core/predict.hpp"

namespace chute {
namespace {

// kRestSince, then the effects' columns; a name may appear once.
std::vector<GrainColumn> all_columns(const GrainColumn& own, const std::vector<GrainColumn>& fx) {
  std::vector<GrainColumn> out{own};
  for (const GrainColumn& c : fx) {
    for (const GrainColumn& o : out)
      if (o.name == c.name)
        throw std::logic_error("two per-grain columns named '" + std::string(c.name) + "'");
    out.push_back(c);
  }
  return out;
}

}  // namespace

template <int D, Mode M>
Kernel<D, M>::Kernel(const World<D>& w_, const State<D>& s,
                     const std::vector<GrainColumn>& effect_columns)
    : w(w_),
      n(s.size()),
      column_specs(all_columns(kRestSince, effect_columns)),
      columns(column_specs.size()),
      rest_since(columns[0]) {
  grains.resize(n);
  mass = s.mass;
  for (std::size_t c = 0; c < columns.size(); ++c) columns[c].assign(n, column_specs[c].initial);
  count.assign(n, 0);
  status.assign(n, kInPlay);
  near.assign(n, 0);
  ev.assign(n, Event{});
  id.resize(n);
  for (int i = 0; i < n; ++i) id[i] = i;
  scale0 = kGrowth ? w.scale : 1.0;
  for (int i = 0; i < n; ++i) {
    grains[i].r = s.r[i];
    grains[i].v = s.v[i];
    grains[i].t = 0.0;
    grains[i].R = kGrowth ? s.radius[i] / w.scale : s.radius[i];
    rmax = std::max(rmax, grains[i].R);
    if (!s.waiting.empty() && s.waiting[i]) {
      status[i] = kWaiting;
      ++n_waiting;
    }
  }
  counters.waiting_max = n_waiting;
  cal.reset(n);
  nb.setup(w.L, w.inv_period, w.h, rmax * std::max(1.0, scale0), n);
  on_ticks.push_back([this] { check_collapse(); });
}

template <int D, Mode M>
Kernel<D, M>::Kernel(const World<D>& w_, const EngineImage<D>& im,
                     const std::vector<GrainColumn>& effect_columns) requires(M != Mode::growth)
    : w(w_),
      n(im.size()),
      column_specs(all_columns(kRestSince, effect_columns)),
      columns(column_specs.size()),
      rest_since(columns[0]) {
  grains.resize(n);
  for (int i = 0; i < n; ++i) {
    grains[i].r = im.r[i];
    grains[i].v = im.v[i];
    grains[i].t = 0.0;
    grains[i].R = im.R[i];
    rmax = std::max(rmax, grains[i].R);
  }
  mass = im.mass;
  for (const ImageColumn& c : im.columns)
    if (std::none_of(column_specs.begin(), column_specs.end(),
                     [&](const GrainColumn& g) { return g.name == c.name; }))
      throw InputError("the engine's image has a per-grain column '" + c.name +
                       "' that no effect of this engine keeps");
  for (std::size_t k = 0; k < columns.size(); ++k) {
    const ImageColumn* c = im.column(column_specs[k].name);
    if (c == nullptr || std::ssize(c->values) != n)
      throw InputError("the engine's image has no per-grain column '" +
                       std::string(column_specs[k].name) + "' of " + std::to_string(n) + " values");
    columns[k] = c->values;
  }
  id = im.id;
  count = im.count;
  status = im.resting;
  n_waiting = static_cast<int>(std::count(status.begin(), status.end(), kWaiting));
  near.assign(n, 0);
  ev.assign(n, Event{});
  origin = im.origin;
  stuck_check_time_ = im.stuck_check_time;
  counters = im.counters;
  tally = im.tally;
  t_rebase = w.rebase_every;
  cal.reset(n);
  nb.setup(w.L, w.inv_period, w.h, rmax, n);
  on_ticks.push_back([this] { check_collapse(); });
}

template <int D, Mode M>
EngineImage<D> Kernel<D, M>::image() const {
  EngineImage<D> im;
  im.r.resize(n);
  im.v.resize(n);
  im.R.resize(n);
  for (int i = 0; i < n; ++i) {
    im.r[i] = grains[i].r;
    im.v[i] = grains[i].v;
    im.R[i] = grains[i].R;
  }
  im.mass = mass;
  for (std::size_t k = 0; k < columns.size(); ++k) {
    const GrainColumn& c = column_specs[k];
    im.columns.push_back(
        {std::string(c.name), c.initial, c.clock, std::string(c.units), columns[k]});
  }
  im.id = id;
  im.count = count;
  im.resting = status;
  im.origin = origin;
  im.stuck_check_time = stuck_check_time_;
  im.counters = counters;
  im.tally = tally;
  return im;
}

template <int D, Mode M>
void Kernel<D, M>::predict(int i) {
  const Grain<D>& p = grains[i];
  // Its cube drifts at `drift` along y: centre c + drift now, relative velocity v - drift.
  const double c_y = nb.centre(i)[1] + drift * now, v_y = p.v[1] - drift;
  if (asleep(i)) {  // a sleeper waits (the grains that move find it) until its cube drifts off
    ev[i] = Event{};
    cal.update(i, drift == 0.0 ? kNever : now + cube_exit_time(p.r[1], v_y, 0.0, c_y, w.h));
    return;
  }
  const double ay = acc_y(i);
  Event e;
  double best = kNever;
  for (int a = 0; a < D; ++a) {
    const double t = a == 1 ? cube_exit_time(p.r[a], v_y, ay, c_y, w.h)
                            : cube_exit_time(p.r[a], p.v[a], 0.0, nb.centre(i)[a], w.h);
    best = t < best ? t : best;
  }
  if (kGravity && drift != 0.0) best = std::min(best, face_reach_time(i, c_y));
  const double s_now = scale_at(now), rho_dot = kGrowth ? w.gamma * p.R : 0.0;
  for (std::uint8_t mask = near[i]; mask; mask &= mask - 1) {
    const int f = __builtin_ctz(mask);
    const Face& F = w.faces[f];
    if (resting(i) && F.axis == 1 && F.side == 0) continue;
    const Exit x = face_time(F.side, p.r[F.axis], p.v[F.axis], F.axis == 1 ? ay : 0.0, w.L[F.axis],
                             p.R * s_now, rho_dot);
    if (x.t < best) {
      best = x.t;
      e.kind = x.apex ? kApex : kFace;
      e.partner = f;
    }
  }
  for (const std::int32_t* it = nb.begin(i); it != nb.end(i); ++it) {
    const int k = Neighbours<D>::partner(*it);
    Vec<D> rk, vk;
    pos_at(k, rk, vk);
    const Vec<D> dr = rk - p.r + nb.offset(*it), dv = vk - p.v;
    const double S = p.R + grains[k].R;
    double t;
    if (kGravity && resting(i) != resting(k)) {
      Vec<D> acc = Vec<D>::Zero();
      acc[1] = status[i] ? -w.g : w.g;
      if (best > kRestHorizon) {  // look ahead a bounded time; predict again at its end
        best = kRestHorizon;
        e.kind = kCube;
        e.partner = -1;
      }
      t = pair_time_accelerated<D>(dr, dv, acc, S, best);
    } else if constexpr (kGrowth) {
      t = pair_time<D>(dr, dv, S, s_now, w.gamma);
    } else {
      // Relative motion is linear: f(t) = C + 2 b t + |dv|^2 t^2 >= C + 2 b t, so a receding pair
      // (b >= 0) never meets and an approaching one not before C / (-2 b): beyond `best` (with a
      // margin far above round-off in the root) it cannot win, and its root is not computed.
      // One branch for both tests, mostly taken: easier to predict than b >= 0 alone.
      const double b = dr.dot(dv), C = dr.squaredNorm() - S * S;
      if ((b >= 0.0) | (C >= -2.0 * b * best * (1.0 + 1e-9))) continue;
      t = pair_exit_time(dv.squaredNorm(), b, C);
    }
    if (t < best) {
      best = t;
      e.kind = kPair;
      e.partner = k;
      e.partner_count = count[k];
    }
  }
  if (e.kind == kPair && best == 0.0) {  // overlapping and approaching, or touching exactly
    Vec<D> rk, vk;
    pos_at(e.partner, rk, vk);
    const double S = (p.R + grains[e.partner].R) * s_now;
    e.at_once = nb.image(rk - p.r).squaredNorm() < S * S;
  }
  ev[i] = e;
  cal.update(i, now + best);
}

template <int D, Mode M>
void Kernel<D, M>::exit_cube(int i) {
  advance_grain(i);
  wrap(grains[i].r);
  place_cube(i);
  nb.rebuild(i);
  ++counters.cube_exits;
  predict(i);
}

template <int D, Mode M>
void Kernel<D, M>::check_overlap(int i, int j, double overlap) {
  if (overlap > counters.max_overlap) counters.max_overlap = overlap;
  if (overlap > 0.0) ++counters.overlapping;
  if (overlap > w.overlap_tolerance)
    throw InvariantError("grains " + std::to_string(id[i]) + " and " + std::to_string(id[j]) +
                         " overlap by " + std::to_string(overlap) +
                         " a at t = " + std::to_string(time()));
}

template <int D, Mode M>
void Kernel<D, M>::place_cube(int i) {
  const Vec<D>& r = grains[i].r;
  const double pad = grains[i].R * pad_scale();
  nb.place(i, cube_frame(r), pad);
  std::uint8_t mask = 0;
  for (std::size_t f = 0; f < w.faces.size(); ++f) {
    const Face& F = w.faces[f];
    const double x = r[F.axis];
    const bool reach = F.side == 0 ? x - w.h - pad <= 0.0 : x + w.h + pad >= w.L[F.axis];
    if (reach) mask |= static_cast<std::uint8_t>(1u << f);
  }
  if (kGravity && drift != 0.0) {  // a y face within h of reach is near (face_reach_time())
    const double c_y = nb.centre(i)[1] + drift * now;
    for (std::size_t f = 0; f < w.faces.size(); ++f)
      if (w.faces[f].axis == 1 && reach_gap(w.faces[f], c_y, pad) <= w.h)
        mask |= static_cast<std::uint8_t>(1u << f);
  }
  near[i] = mask;
}

template <int D, Mode M>
void Kernel<D, M>::rebase(double t) {
  now = t;
  for (int i = 0; i < n; ++i)
    if (status[i] != kWaiting) advance_grain(i);
  origin += t;
  scale0 = scale_at(t);
  for (int i = 0; i < n; ++i) grains[i].t = 0.0;
  for (std::size_t k = 0; k < columns.size(); ++k)
    if (column_specs[k].clock)
      for (double& x : columns[k]) x -= t;
  now = 0.0;
  if constexpr (kGrowth) {
    thermostat();
    t_rebase = std::min(w.rebase_every, 0.01 / w.gamma);
  } else {
    t_rebase = w.rebase_every;
  }
  for (int i = 0; i < n; ++i) wrap(grains[i].r);
  sort_by_cell();
  resync(true);
  ++counters.rebases;
  if (on_rebase) on_rebase();
}

// Cubes, neighbour lists and events from scratch. A resumed image is wrapped already and is not
// wrapped again: wrapping is not idempotent to the last bit near a periodic face. Grains out of
// the box stay out of the grid.
template <int D, Mode M>
void Kernel<D, M>::resync(bool wrap_first) {
  relist_all(wrap_first);
  resynced();
  cal.retune(now);
}

template <int D, Mode M>
void Kernel<D, M>::relist_all(bool wrap_first) {
  if (wrap_first)
    for (int i = 0; i < n; ++i) wrap(grains[i].r);
  if (drift_on()) {
    drift = median_fall();
    // Over [0, t_rebase] the centres r_y - drift t stay within this span of y; beyond 3 L_y the
    // end cells hold the rest (correct, only more crowded: clamping keeps neighbouring cells).
    const double sweep = std::clamp(-drift * t_rebase, -3.0 * w.L[1], 3.0 * w.L[1]);
    nb.span(1, std::min(0.0, sweep), w.L[1] + std::max(0.0, sweep));
  } else {
    nb.clear();
  }
  for (int i = 0; i < n; ++i)
    if (status[i] != kWaiting) place_cube(i);
  nb.rebuild_all(n);
  for (int i = 0; i < n; ++i) {
    if (status[i] == kWaiting) {
      near[i] = 0;
      cal.update(i, kNever);
    } else {
      predict(i);
    }
  }
  t_redrift = drift_on() ? now + kRedriftEvery : kNever;
  t_sync = std::min(t_rebase, t_redrift);
}

// Storage order follows the cell grid, so a grain's neighbours sit nearby in memory (counting
// sort by cell; stable, so the order is a pure function of the state). Identities move along.
template <int D, Mode M>
void Kernel<D, M>::sort_by_cell() {
  std::vector<int> start(nb.cell_count() + 1, 0), order(n);
  std::vector<int> key(n);
  for (int i = 0; i < n; ++i) ++start[(key[i] = nb.cell_index(grains[i].r)) + 1];
  for (int c = 0; c < nb.cell_count(); ++c) start[c + 1] += start[c];
  for (int i = 0; i < n; ++i) order[start[key[i]]++] = i;
  auto permute = [&](auto& v) {
    auto old = v;
    for (int k = 0; k < n; ++k) v[k] = old[order[k]];
  };
  permute(grains);
  permute(mass);
  for (std::vector<double>& c : columns) permute(c);
  permute(count);
  permute(status);
  permute(id);
}

// Growth pumps energy in; rescale to the preparation temperature at each rebase.
template <int D, Mode M>
void Kernel<D, M>::thermostat() {
  double e = 0.0;
  for (int i = 0; i < n; ++i) e += mass[i] * grains[i].v.squaredNorm();
  const double kT = e / (D * std::max(n, 1));
  if (kT <= 0.0) return;
  const double f = std::sqrt(w.temperature / kT);
  for (int i = 0; i < n; ++i) grains[i].v *= f;
}

template <int D, Mode M>
State<D> Kernel<D, M>::state() const {
  State<D> s;
  s.r.resize(n);
  s.v.resize(n);
  s.radius.resize(n);
  s.mass.resize(n);
  if (n_waiting > 0) s.waiting.assign(n, 0);
  const double sc = scale_at(now);
  for (int i = 0; i < n; ++i) {
    const int k = id[i];
    if (status[i] == kWaiting) {
      s.r[k] = grains[i].r;
      s.v[k] = grains[i].v;
    } else {
      pos_at(i, s.r[k], s.v[k]);
    }
    for (int a = 0; a < D; ++a)
      if (w.inv_period[a] != 0.0) s.r[k][a] -= w.L[a] * std::floor(s.r[k][a] * w.inv_period[a]);
    s.radius[k] = grains[i].R * sc;
    s.mass[k] = mass[i];
    if (status[i] == kWaiting) s.waiting[k] = 1;
  }
  return s;
}

template <int D, Mode M>
double Kernel<D, M>::waiting_integral(bool by_mass) const {
  double s = by_mass ? counters.waiting_mass_time : counters.waiting_time;
  for (int i = 0; i < n; ++i)
    if (status[i] == kWaiting) s += (by_mass ? mass[i] : 1.0) * (now - rest_since[i]);
  return s;
}

template <int D, Mode M>
void Kernel<D, M>::finish(double t_abs) {
  now = t_abs - origin;
  for (int k = 0; k < n; ++k) {
    if (status[k] == kWaiting) continue;
    advance_grain(k);
    if (resting(k)) tally_rest(k);  // kOnFloor or kAsleep: the floor carries them
  }
}

template <int D, Mode M>
void Kernel<D, M>::check_collapse() {
  if ((counters.events & 0x3FFFFF) != 0) return;
  const double t_now = time();
  if ((t_now - stuck_check_time_) * kCollapseRate * n < 0x400000)
    throw InvariantError("simulated time is not advancing at t = " + std::to_string(t_now) +
                         " (more than 1e7 events per grain per time unit: inelastic "
                         "collapse): switch on or raise the rest rule ([gravity] "
                         "sleep_speed) or enable the TC "
                         "model ([restitution] tc)");
  stuck_check_time_ = t_now;
}

template class Kernel<2, Mode::free>;
template class Kernel<2, Mode::gravity>;
template class Kernel<2, Mode::growth>;
template class Kernel<3, Mode::free>;
template class Kernel<3, Mode::gravity>;
template class Kernel<3, Mode::growth>;

}  // namespace chute
