// The sieve at the bottom and its re-entry rules (docs/model.md, "The sieve and re-entry"). A
// grain reaching the sieve is reflected with probability p (an independent draw at each arrival);
// otherwise it leaves the box, keeping its velocity (and with drop > 0,
// v_y -> -sqrt(v_y^2 + 2 g drop), as if it had fallen `drop` more), for the first free spot of the
// entry band below the lid. What a grain does when no spot is free is the face's Reentry:
// - line: it joins the end of the waiting line; the head of the line tries again entry_retry
//   later (the only event the line has), the grains behind it waiting their turn. Nothing is
//   reflected in place of a blocked entry, so the reflected fraction is p.
// - capped: it is reflected at the sieve instead (counted in entry_blocked and in the face's
//   hits), so the top caps the flux and the reflected fraction is p or more.
// The line also serves grains that wait in a start (under either rule, and in an engine with no
// sieve: they enter from the lid's layer).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>

#include "core/kernel.hpp"
#include "core/rng.hpp"
#include "core/roots.hpp"
#include "effects/responses.hpp"

namespace chute {

class Sieve {
 public:
  static constexpr WallKind kind = WallKind::sieve;

  template <int D>
  explicit Sieve(const World<D>& w) : retry_(w.entry_retry) {
    for (const Face& f : w.faces)
      if (f.kind == kind) depth_ = f.entry_depth;
  }

  template <class L>
  bool respond(L& e, int i, const Face& F, double rho_dot) {
    if (uniform(e.w.seed, Stream::sieve, e.id[i], e.count[i]) < F.p)
      return Reflect::respond(e, i, F, rho_dot);
    typename L::Vector spot;
    const bool capped = F.reentry == Reentry::capped;
    if (capped && !find_spot(e, i, spot)) {
      ++e.counters.entry_blocked;
      return Reflect::respond(e, i, F, rho_dot);  // the loop counts it as a hit
    }
    if (!e.face_sinks.empty()) {
      const typename L::Vector zero = L::Vector::Zero();
      e.report(
          FaceHit{e.time(), e.id[i], 2 * F.axis + F.side, true, zero.data(), e.grains[i].r.data()});
    }
    leave(e, i, F);
    if (capped) {
      place(e, i, spot);
    } else {
      e.counters.waiting_max = std::max<long long>(e.counters.waiting_max, e.n_waiting);
      line_.push_back(i);
      if (line_.size() == 1) serve(e);
    }
    return false;
  }
  template <class L>
  void event(L& e, int) {
    serve(e);
  }
  // Storage indices change at every rebase: the line is rebuilt in the order the grains joined it
  // (time of transmission, then identity), which is also how a resumed engine finds it.
  template <class L>
  void resync(L& e) {
    line_.clear();
    for (int i = 0; i < e.n; ++i)
      if (e.status[i] == L::kWaiting) line_.push_back(i);
    std::sort(line_.begin(), line_.end(), [&](int a, int b) {
      return e.rest_since[a] != e.rest_since[b] ? e.rest_since[a] < e.rest_since[b]
                                                : e.id[a] < e.id[b];
    });
    if (!line_.empty()) e.template schedule<Sieve>(line_.front(), e.now + retry_);
  }

 private:
  // The grain leaves the box and waits at its own x (and z) just below the lid until placed.
  template <int D, Mode M>
  void leave(Kernel<D, M>& k, int i, const Face& F) {
    Grain<D>& p = k.grains[i];
    ++k.tally[2].transmitted;
    if (F.drop > 0.0) {
      const double vy = -std::sqrt(p.v[1] * p.v[1] + 2.0 * k.w.g * F.drop);
      k.counters.feed_momentum += k.mass[i] * (vy - p.v[1]);
      p.v[1] = vy;
    }
    k.nb.remove(i);
    k.near[i] = 0;
    p.r[1] = k.w.L[1] - p.R;
    p.t = k.now;
    k.status[i] = Kernel<D, M>::kWaiting;
    k.rest_since[i] = k.now;
    ++k.n_waiting;
    k.cal.update(i, kNever);
  }

  // The head of the line enters if it can, then the next, and so on; the first that cannot is
  // tried again after entry_retry.
  template <class L>
  void serve(L& e) {
    while (!line_.empty() && enter(e, line_.front())) line_.pop_front();
    if (!line_.empty()) e.template schedule<Sieve>(line_.front(), e.now + retry_);
  }

  // An entry attempt of a waiting grain: the first free spot (find_spot), or a retry counted.
  template <int D, Mode M>
  bool enter(Kernel<D, M>& k, int i) {
    Vec<D> c;
    if (!find_spot(k, i, c)) {
      ++k.counters.entry_retries;
      return false;
    }
    place(k, i, c);
    return true;
  }

  // In each layer from just below the lid down to the entry depth (layers one largest diameter
  // apart), the grain's own spot (x, and z in 3D) first, then 15 random spots; the first spot
  // where grain i overlaps no other grain in the box goes to `c`.
  template <int D, Mode M>
  bool find_spot(Kernel<D, M>& k, int i, Vec<D>& c) {
    const Grain<D>& p = k.grains[i];
    const double rho = p.R;
    const double depth = std::min(depth_, k.w.L[1] - 2.0 * rho);  // never below the floor
    const int layers = 1 + static_cast<int>(depth / (2.0 * k.rmax));
    ++k.count[i];  // a fresh set of random spots at every attempt
    const Vec<D> own = p.r;
    for (int attempt = 0; attempt < 16 * layers; ++attempt) {
      c = own;
      c[1] = k.w.L[1] - rho - 2.0 * k.rmax * (attempt / 16);
      if (attempt % 16 > 0)
        for (int a = 0; a < D; ++a) {
          if (a == 1) continue;
          const double u = uniform(k.w.seed, Stream::reentry, k.id[i],
                                   (std::uint64_t{k.count[i]} << 16) + 4 * attempt + a);
          c[a] = k.w.inv_period[a] != 0.0 ? u * k.w.L[a] : rho + u * (k.w.L[a] - 2.0 * rho);
        }
      bool free = true;
      k.nb.for_cells_around(k.cube_frame(c), [&](int m) {
        if (!free || m == i) return;
        Vec<D> rm, vm;
        k.pos_at(m, rm, vm);
        const double s = rho + k.grains[m].R;
        free = k.nb.image(rm - c).squaredNorm() >= s * s;
      });
      if (free) return true;
    }
    return false;
  }

  // Waiting grain i enters the box at spot c, keeping its velocity.
  template <int D, Mode M>
  void place(Kernel<D, M>& k, int i, const Vec<D>& c) {
    Grain<D>& p = k.grains[i];
    p.r = c;
    p.t = k.now;
    k.status[i] = Kernel<D, M>::kInPlay;
    k.counters.waiting_time += k.now - k.rest_since[i];
    k.counters.waiting_mass_time += k.mass[i] * (k.now - k.rest_since[i]);
    --k.n_waiting;
    ++k.counters.reentries;
    k.place_cube(i);
    k.nb.rebuild(i);
    k.predict(i);
  }

  double retry_, depth_ = 0.0;     // entry_retry; the sieve's entry_depth (0: the lid's layer)
  std::deque<std::int32_t> line_;  // first in first out (storage indices)
};

}  // namespace chute
