// The event loop: pop the earliest grain event, skip it if its partner has moved on (counters),
// advance the grains it names, apply it, predict again. It never names an effect beyond Mode.
#pragma once
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <functional>
#include <string>
#include <vector>

#include "core/calendar.hpp"
#include "core/engine_image.hpp"
#include "core/flight.hpp"
#include "core/neighbours.hpp"
#include "core/predict.hpp"
#include "core/rng.hpp"
#include "core/world.hpp"

namespace chute {

template <int D, Mode M>
class Engine {
  static constexpr bool kGravity = M == Mode::gravity;
  static constexpr bool kGrowth = M == Mode::growth;
  enum Kind : std::uint8_t { kPair, kFace, kApex, kCube, kEnter };
  // resting_[i]: kInPlay, kOnFloor (held by the floor, no gravity), kWaiting (transmitted by the
  // sieve, out of the box in the waiting line: not listed, not moving; r is its entry spot and v
  // the velocity it re-enters with), kAsleep (the rest rule, core/engine_rest.hpp: v = 0, no
  // gravity, no events of its own; an obstacle of infinite mass until an impact wakes it).
  enum Rest : std::uint8_t { kInPlay = 0, kOnFloor = 1, kWaiting = 2, kAsleep = 3 };
  static constexpr double kRestHorizon = 1.0;   // look-ahead of a pair with one resting grain
  static constexpr double kCollapseRate = 1e7;  // events per grain per time unit: collapse
  struct Event {
    std::int32_t partner = -1;  // grain (kPair) or face index into faces_ (kFace, kApex)
    std::uint32_t partner_count = 0;
    Kind kind = kCube;
  };

 public:
  Engine(const World<D>& w, const State<D>& s);
  // Resumes from an image taken by image(): the same continuation as the engine it came from.
  Engine(const World<D>& w, const EngineImage<D>& im) requires(M != Mode::growth);

  // Process events up to absolute time t; on return every grain is at t.
  void run_until(double t);
  double time() const { return origin_ + now_; }
  State<D> state() const;
  // The engine right after a clock rebase; call it only from the rebase hook.
  EngineImage<D> image() const;
  // Called after every clock rebase but the first (at construction), inside run_until().
  void on_rebase(std::function<void()> hook) { on_rebase_ = std::move(hook); }
  // Called every 2^16 events inside run_until() (watchdogs: stalls, signals). The hook may call
  // rebase_now() and then image(), and may throw to end the run.
  void on_tick(std::function<void()> hook) { on_tick_ = std::move(hook); }
  void rebase_now() { rebase(now_); }

  // Deliver pair collisions and/or face hits to `sink` from now on.
  void add_sink(EventSink* sink, bool pairs, bool faces) {
    if (pairs) pair_sinks_.push_back(sink);
    if (faces) face_sinks_.push_back(sink);
  }
  void set_progress(double every_seconds, double t_total) {
    progress_every_ = every_seconds;
    t_total_ = t_total;
  }

  Counters counters;
  std::array<FaceTally, 6> tally{};  // indexed 2 * axis + side

 private:
  double scale_at(double t) const { return kGrowth ? scale0_ + w_.gamma * t : 1.0; }
  double pad_scale() const { return kGrowth ? scale_at(t_rebase_) : 1.0; }
  bool resting(int i) const { return kGravity && resting_[i] != kInPlay; }
  bool asleep(int i) const { return kGravity && resting_[i] == kAsleep; }
  double acc_y(int i) const { return kGravity && resting_[i] == kInPlay ? -w_.g : 0.0; }
  // Grains in play or on the floor only: a waiting grain is in no list and never advanced (its r
  // and v are its entry spot and velocity); the loops over all grains skip it.
  void advance_grain(int i) { advance<D, kGravity>(g_[i], resting(i), w_.g, now_); }
  void pos_at(int k, Vec<D>& r, Vec<D>& v) const {
    position_at<D, kGravity>(g_[k], resting(k), w_.g, now_, r, v);
  }
  void schedule_entry(int h) {  // the head of the waiting line tries again after entry_retry
    ev_[h] = Event{};
    ev_[h].kind = kEnter;
    cal_.update(h, now_ + w_.entry_retry);
  }

  void predict(int i);
  void collide(int i, int j);
  void hit_face(int i, int f, bool apex);
  void exit_cube(int i);
  void check_overlap(int i, int j, double overlap);
  void meet_sleeper(int i, int k);
  void fall_asleep(int i);
  bool try_sleep(int i);
  void wake(int k);
  void book_to_faces(const Vec<D>& dp);
  void transmit(int i, const Face& F);
  bool enter(int i);
  void serve_line();
  void order_line();
  void recentre(int i) {
    wrap(g_[i].r);
    place_cube(i);
  }
  void place_cube(int i);
  void rebase(double t);
  void resync(bool wrap_first);
  void thermostat();
  void sort_by_cell();
  // A resting grain is held up by the floor (kOnFloor) or, through the sleeping pile, by the bottom
  // face (kAsleep): that face takes -m g per unit time (momentum along y).
  void tally_rest(int i) {  // only for grains kOnFloor or kAsleep
    tally[2].momentum[1] -= mass_[i] * w_.g * (now_ - rest_since_[i]);
    rest_since_[i] = now_;
  }
  void wrap(Vec<D>& r) const {  // into [0, L) on periodic axes
    for (int a = 0; a < D; ++a)
      if (w_.inv_period[a] != 0.0) r[a] -= w_.L[a] * std::floor(r[a] * w_.inv_period[a]);
  }
  void report_progress();

 public:
  int waiting() const { return n_waiting_; }
  // Grains in the waiting line, integrated over time since construction: their number (grain x
  // time) or, with by_mass, their mass (M x time; gravity acts on the grains in the box only).
  double waiting_integral(bool by_mass = false) const;

 private:
  World<D> w_;
  int n_ = 0;
  std::vector<Grain<D>> g_;
  std::vector<double> mass_, last_, rest_since_;
  std::vector<std::int32_t> id_;  // grain identity (input order); storage is sorted by cell
  std::vector<std::uint32_t> count_;
  std::vector<std::uint8_t> resting_, near_;
  std::vector<Event> ev_;
  Calendar cal_;
  Neighbours<D> nb_;
  double now_ = 0.0, origin_ = 0.0, scale0_ = 1.0, t_rebase_ = 0.0, rmax_ = 0.0;
  std::vector<EventSink*> pair_sinks_, face_sinks_;
  std::function<void()> on_rebase_, on_tick_;
  double progress_every_ = 0.0, t_total_ = 0.0, t_start_ = 0.0, last_progress_wall_ = 0.0;
  long long last_progress_events_ = 0;
  double stuck_check_time_ = -1.0;
  int n_waiting_ = 0;
  int sieve_ = 0;                    // index of the sieve in w_.faces (set at construction)
  std::deque<std::int32_t> line_;    // the waiting line, first in first out (storage indices)
  std::vector<std::int32_t> woken_;  // scratch of wake()
  std::chrono::steady_clock::time_point wall0_ = std::chrono::steady_clock::now();
};

}  // namespace chute

#include "core/engine_events.hpp"
#include "core/engine_rest.hpp"
#include "core/engine_setup.hpp"
