// The event loop of one assembly of effects Fx (effects/assembly.hpp): pop the earliest grain
// event, skip it if its partner has moved on (counters), advance the grains it names, apply it,
// predict again. What a pair collision (paper Eq. 1) and a face hit do beyond the kinematics is
// asked of the effects through the hooks of core/effect.hpp; an effect that is not in Fx is not
// compiled.
#pragma once
#include <cstddef>
#include <iterator>
#include <tuple>
#include <type_traits>
#include <vector>

#include "core/effect.hpp"
#include "core/kernel.hpp"

namespace chute {

template <int D, Mode M, class... Fx>
class Loop final : public Kernel<D, M> {
  using K = Kernel<D, M>;

 public:
  using K::kGrowth, K::kPair, K::kFace, K::kApex, K::kCube, K::kEffect;
  using K::w, K::grains, K::mass, K::count, K::ev, K::cal, K::nb, K::now, K::origin, K::t_rebase,
      K::t_redrift, K::t_sync, K::counters, K::tally, K::pair_sinks, K::face_sinks, K::id,
      K::on_ticks;
  using typename K::Event;

  Loop(const World<D>& w_, const State<D>& s) : K(w_, s, effect_columns()), fx_(make<Fx>(w_)...) {
    this->rebase(0.0);
  }
  Loop(const World<D>& w_, const EngineImage<D>& im)
      : K(w_, im, effect_columns()), fx_(make<Fx>(w_)...) {
    this->resync(false);
  }

  // Column k of those effect E declares (E::columns; core/columns.hpp), in storage order.
  template <class E>
  double* column(int k) {
    return this->columns[column_base<E>() + k].data();
  }

  void run_until(double t_abs) override {
    while (true) {
      const double t_stop = t_abs - origin;
      const int i = cal.top();
      const double t = cal.time(i);
      if (t >= t_sync && t_sync < t_stop) {  // a clock rebase, or a new drift of the cubes
        if (t_rebase <= t_redrift)
          this->rebase(t_rebase);
        else
          this->redrift(t_redrift);
        continue;
      }
      if (t >= t_stop) break;
      now = t;
      const Event e = ev[i];
      if (const int k = cal.second(); k >= 0) {  // the likely next event: start its misses now
        __builtin_prefetch(&grains[k]);
        __builtin_prefetch(nb.list_address(k));
      }
      switch (e.kind) {
        case kPair:
          if (count[e.partner] != e.partner_count) {
            ++counters.stale;
            this->advance_grain(i);
            this->predict(i);
            continue;
          }
          counters.collide_now += e.at_once;
          collide(i, e.partner);
          break;
        case kFace:
          hit_face(i, e.partner, false);
          break;
        case kApex:
          hit_face(i, e.partner, true);
          break;
        case kCube:
          this->exit_cube(i);
          break;
        case kEffect:
          event(e.partner, i, std::index_sequence_for<Fx...>{});
          break;
      }
      if ((++counters.events & 0xFFFF) == 0)
        for (const auto& hook : on_ticks) hook();
    }
    this->finish(t_abs);
  }

  // Pair collision of i and j, both predicted to touch now: Eq. 1, |J| = (1 + mu) m_i m_j /
  // (m_i + m_j) v_n along the unit normal q from i to j, with mu from restitution(); during
  // growth v_n includes the growth of the radii and mu = 1.
  void collide(int i, int j) {
    if ((pair_hook(std::get<Fx>(fx_), i, j) || ...)) return;
    this->advance_grain(i);
    this->advance_grain(j);
    Grain<D>&a = grains[i], &b = grains[j];
    const Vec<D> dr = nb.image(b.r - a.r);
    const double dist = dr.norm(), s_now = this->scale_at(now);
    const double S = (a.R + b.R) * s_now;
    this->check_overlap(i, j, S - dist);
    const Vec<D> q = dr / dist;
    const double u = (a.v - b.v).dot(q);  // approach speed v_n
    const double u_eff = u + (kGrowth ? w.gamma * (a.R + b.R) : 0.0);
    const double mu = restitution(i, j, u);
    double J = 0.0;
    if (u_eff > 0.0) {
      const double mi = mass[i], mj = mass[j];
      J = (1.0 + mu) * mi * mj / (mi + mj) * u_eff;  // Eq. 1: |J|
      a.v -= (J / mi) * q;
      b.v += (J / mj) * q;
    } else {
      ++counters.grazing;
    }
    contact(i, j);
    ++count[i];
    ++count[j];
    ++counters.collisions;
    if (!pair_sinks.empty()) {
      const Vec<D> rj = a.r + dr;
      this->report(PairHit{this->time(), id[i], id[j], J, q.data(), a.r.data(), rj.data(),
                           a.R * s_now, b.R * s_now});
    }
    after(i);
    after(j);
    this->predict(i);
    this->predict(j);
  }

  // mu of a pair collision at approach speed v_n: 1, then each restitution hook in turn.
  double restitution(int i, int j, double vn) {
    double mu = 1.0;
    (restitution_hook(std::get<Fx>(fx_), i, j, vn, mu), ...);
    return mu;
  }

  // After the impulse: a grain resting on the floor is lifted; then each contact hook.
  void contact(int i, int j) {
    this->lift(i);
    this->lift(j);
    (contact_hook(std::get<Fx>(fx_), i, j), ...);
  }

  // Effect E's event for grain i at time t (its only pending event).
  template <class E>
  void schedule(int i, double t) {
    ev[i] = Event{};
    ev[i].kind = kEffect;
    ev[i].partner = index_of<E>();
    cal.update(i, t);
  }

 private:
  template <class E>
  static E make(const World<D>& w_) {
    if constexpr (std::is_constructible_v<E, const World<D>&>)
      return E(w_);
    else
      return E{};
  }
  template <class E, std::size_t... k>
  static constexpr int index_of(std::index_sequence<k...>) {
    return ((std::is_same_v<E, Fx> ? static_cast<int>(k) : 0) + ...);
  }
  template <class E>
  static constexpr int index_of() {
    return index_of<E>(std::index_sequence_for<Fx...>{});
  }

  // The per-grain columns of the effects, in the assembly's order, after the kernel's one.
  static std::vector<GrainColumn> effect_columns() {
    std::vector<GrainColumn> out;
    auto add = [&]<class E>(E*) {
      if constexpr (HasColumns<E>)
        out.insert(out.end(), std::begin(E::columns), std::end(E::columns));
    };
    (add(static_cast<Fx*>(nullptr)), ...);
    return out;
  }
  template <class E>
  static constexpr int column_count() {
    if constexpr (HasColumns<E>)
      return static_cast<int>(std::size(E::columns));
    else
      return 0;
  }
  template <class E>
  static constexpr int column_base() {
    static_assert((std::is_same_v<E, Fx> || ...), "column<E>: E is not in this assembly");
    int base = 1;  // columns[0]: the kernel's rest_since
    bool found = false;
    ((found = found || std::is_same_v<E, Fx>, base += found ? 0 : column_count<Fx>()), ...);
    return base;
  }

  // The face hit of grain i at face f (apex: i was inside the face by round-off and turned back
  // there): on the plane exactly, then the response of the face's kind, the settle hooks, the
  // face's tally (m (v_before - v_after)), the sinks and the after hooks.
  void hit_face(int i, int f, bool apex) {
    this->advance_grain(i);
    const Face& F = w.faces[f];
    Grain<D>& p = grains[i];
    const int a = F.axis;
    const double rho = p.R * this->scale_at(now), rho_dot = kGrowth ? w.gamma * p.R : 0.0;
    const Vec<D> before = p.v;
    p.r[a] = F.side == 0 ? rho : w.L[a] - rho;  // on the surface exactly: no drift of round-off
    if (apex) {
      p.v[a] = 0.0;
      ++counters.apexes;
    }
    ++count[i];
    bool stays = true;
    (respond(std::get<Fx>(fx_), i, F, rho_dot, stays) || ...);
    if (!stays) return;  // it left the box
    (settle_hook(std::get<Fx>(fx_), i, F, rho), ...);
    const Vec<D> dp = mass[i] * (before - p.v);
    FaceTally& tal = tally[2 * a + F.side];
    for (int k = 0; k < D; ++k) tal.momentum[k] += dp[k];
    ++tal.hits;
    ++counters.face_hits;
    if (!face_sinks.empty())
      this->report(FaceHit{this->time(), id[i], 2 * a + F.side, false, dp.data(), p.r.data()});
    after(i);
    this->predict(i);
  }

  void after(int i) { (after_hook(std::get<Fx>(fx_), i), ...); }

  void resynced() override { (resync_hook(std::get<Fx>(fx_)), ...); }

  template <std::size_t... k>
  void event(int effect, int i, std::index_sequence<k...>) {
    ((effect == static_cast<int>(k) ? event_hook(std::get<k>(fx_), i) : void()), ...);
  }

  // Each hook of effect E, or nothing when E has none.
  template <class E>
  bool respond(E& e, int i, const Face& F, double rho_dot, bool& stays) {
    if constexpr (FaceResponse<E, Loop>) {
      if (F.kind != E::kind) return false;
      stays = e.respond(*this, i, F, rho_dot);
      return true;
    }
    return false;
  }
  template <class E>
  bool pair_hook(E& e, int i, int j) {
    if constexpr (PairHook<E, Loop>) return e.pair(*this, i, j);
    return false;
  }
  template <class E>
  void restitution_hook(E& e, int i, int j, double vn, double& mu) {
    if constexpr (RestitutionHook<E, Loop>) e.restitution(*this, i, j, vn, mu);
  }
  template <class E>
  void contact_hook(E& e, int i, int j) {
    if constexpr (ContactHook<E, Loop>) e.contact(*this, i, j);
  }
  template <class E>
  void settle_hook(E& e, int i, const Face& F, double rho) {
    if constexpr (SettleHook<E, Loop>) e.settle(*this, i, F, rho);
  }
  template <class E>
  void after_hook(E& e, int i) {
    if constexpr (AfterHook<E, Loop>) e.after(*this, i);
  }
  template <class E>
  void event_hook(E& e, int i) {
    if constexpr (EventHook<E, Loop>) e.event(*this, i);
  }
  template <class E>
  void resync_hook(E& e) {
    if constexpr (ResyncHook<E, Loop>) e.resync(*this);
  }

  std::tuple<Fx...> fx_;
};

}  // namespace chute
