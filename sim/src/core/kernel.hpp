// The parts of the engine that no effect changes: the grains in storage order (sorted by cell),
// the calendar, the neighbour cubes (drifting along y where the world asks) and lists,
// prediction, cube exits, clock rebases and new drifts, the state and the image. The event loop
// (core/loop.hpp) and the effects (effects/) work on these parts through the public members;
// nothing else sees a Kernel: the engine handle (core/engine.hpp) owns one, assembled from the
// world's effects (effects/assembly.hpp).
#pragma once
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/calendar.hpp"
#include "core/columns.hpp"
#include "core/engine_image.hpp"
#include "core/flight.hpp"
#include "core/neighbours.hpp"
#include "core/roots.hpp"
#include "core/world.hpp"

namespace chute {

template <int D, Mode M>
class Kernel {
 public:
  static constexpr bool kGravity = M == Mode::gravity;
  static constexpr bool kGrowth = M == Mode::growth;
  using Vector = Vec<D>;
  // A grain's pending event: a pair collision, a face hit (or the apex of a grain inside the face
  // by round-off), a neighbour-cube exit, or an event of the effect numbered `partner` in the
  // assembly (the sieve's entry attempts).
  enum Kind : std::uint8_t { kPair, kFace, kApex, kCube, kEffect };
  // status[i]: kInPlay; kOnFloor (held by the floor: no gravity, slides); kWaiting (out of the
  // box: not listed, not moving, r and v are where and how it comes back); kAsleep (v = 0, no
  // gravity, no events of its own: an obstacle of infinite mass until an effect wakes it).
  enum Status : std::uint8_t { kInPlay = 0, kOnFloor = 1, kWaiting = 2, kAsleep = 3 };
  static constexpr double kRestHorizon = 1.0;   // look-ahead of a pair with one resting grain
  static constexpr double kCollapseRate = 1e7;  // events per grain per time unit: collapse
  // Drifting cubes: their drift is chosen again this often (a flow changes its fall speed over
  // tens of time units; a resync costs about as much as one event per grain).
  static constexpr double kRedriftEvery = 5.0;
  struct Event {
    std::int32_t partner = -1;  // grain (kPair), face index (kFace, kApex) or effect (kEffect)
    std::uint32_t partner_count = 0;
    Kind kind = kCube;
    bool at_once = false;  // kPair: the pair overlaps (round-off) and approaches; collide now
  };

  // The kernel's own per-grain column, columns[0]: when a grain's rest (kOnFloor, kAsleep) or its
  // wait (kWaiting) began.
  static constexpr GrainColumn kRestSince{"rest_since", 0.0, true, "sqrt(a/g)"};

  // The assembly completes construction: rebase(0) from a State, resync(false) from an image.
  // effect_columns: the per-grain columns its effects declare (core/columns.hpp), in its order.
  Kernel(const World<D>& w, const State<D>& s, const std::vector<GrainColumn>& effect_columns);
  Kernel(const World<D>& w, const EngineImage<D>& im,
         const std::vector<GrainColumn>& effect_columns) requires(M != Mode::growth);
  virtual ~Kernel() = default;
  Kernel(const Kernel&) = delete;
  Kernel& operator=(const Kernel&) = delete;

  // Process events up to absolute time t; on return every grain is at t (core/loop.hpp).
  virtual void run_until(double t) = 0;

  double time() const { return origin + now; }
  State<D> state() const;
  EngineImage<D> image() const;
  void rebase(double t);
  // Every grain brought to t, a new drift chosen, cubes and lists rebuilt, events predicted afresh;
  // the clock, the storage order and the effects' pending events are kept.
  void redrift(double t);
  // Grains out of the box, integrated over time since construction: their number (grain x time)
  // or, with by_mass, their mass (M x time; gravity acts on the grains in the box only).
  double waiting_integral(bool by_mass) const;

  double scale_at(double t) const { return kGrowth ? scale0 + w.gamma * t : 1.0; }
  bool resting(int i) const { return kGravity && status[i] != kInPlay; }
  bool asleep(int i) const { return kGravity && status[i] == kAsleep; }
  double acc_y(int i) const { return kGravity && status[i] == kInPlay ? -w.g : 0.0; }
  // Grains in the box only: a waiting grain is in no list and never advanced.
  void advance_grain(int i) { advance<D, kGravity>(grains[i], resting(i), w.g, now); }
  void pos_at(int k, Vec<D>& r, Vec<D>& v) const {
    position_at<D, kGravity>(grains[k], resting(k), w.g, now, r, v);
  }
  // Where a point r of the box sits now in the frame of the drifting cubes (nb's coordinates).
  Vec<D> cube_frame(Vec<D> r) const {
    r[1] -= drift * now;
    return r;
  }
  void predict(int i);
  void exit_cube(int i);
  void place_cube(int i);
  // The overlap S - |r_j - r_i| of a colliding pair: counted, its maximum kept, and beyond the
  // tolerance an InvariantError.
  void check_overlap(int i, int j, double overlap);
  // A resting grain is held up by the floor (kOnFloor) or, through the sleeping pile, by the
  // bottom face (kAsleep): that face takes -m g per unit time (momentum along y).
  void tally_rest(int i) {
    tally[2].momentum[1] -= mass[i] * w.g * (now - rest_since[i]);
    rest_since[i] = now;
  }
  void lift(int i) {  // a pair collision lifts a grain off the floor
    if (kGravity && status[i] == kOnFloor) {
      tally_rest(i);
      status[i] = kInPlay;
    }
  }
  void report(const PairHit& hit) const {
    for (EventSink* s : pair_sinks) s->pair(hit);
  }
  void report(const FaceHit& hit) const {
    for (EventSink* s : face_sinks) s->face(hit);
  }
  // The end of run_until(t_abs): every grain in the box at t_abs, the weight of resting ones
  // booked.
  void finish(double t_abs);

  World<D> w;
  int n = 0;
  std::vector<Grain<D>> grains;
  std::vector<double> mass;
  // Per-grain columns (core/columns.hpp), each in storage order: kRestSince first, then those of
  // the effects (an effect reaches its own through the loop's column<E>(k)). The kernel moves
  // them with the grains, shifts those on the clock at a rebase and images them by name.
  std::vector<GrainColumn> column_specs;
  std::vector<std::vector<double>> columns;
  std::vector<double>& rest_since;         // columns[0]
  std::vector<std::int32_t> id;            // grain identity (input order)
  std::vector<std::uint32_t> count;        // events per grain: prediction tags, RNG counters
  std::vector<std::uint8_t> status, near;  // near: bit f set when face f is within reach
  std::vector<Event> ev;
  Calendar cal;
  Neighbours<D> nb;
  double now = 0.0, origin = 0.0, scale0 = 1.0, t_rebase = 0.0, rmax = 0.0;
  double t_redrift = kNever;  // the next choice of drift without a rebase (kNever: none)
  double t_sync = 0.0;        // min(t_rebase, t_redrift): where the loop stops to resync
  // Speed along y of every neighbour cube (World::drift; 0 otherwise): a cube placed at time t0
  // around r has the centre r + drift (t - t0) y at time t; nb keeps r - drift t0 y.
  double drift = 0.0;
  int n_waiting = 0;
  Counters counters;
  std::array<FaceTally, 6> tally{};  // indexed 2 * axis + side
  std::vector<EventSink*> pair_sinks, face_sinks;
  std::function<void()> on_rebase;              // after every rebase but the first
  std::vector<std::function<void()>> on_ticks;  // every 2^16 events; the first: check_collapse

 protected:
  void resync(bool wrap_first);
  void relist_all(bool wrap_first);  // a new drift, every cube placed, every list and event
  // After every resync: what the effects keep in storage order is rebuilt (the sieve's line).
  virtual void resynced() = 0;

 private:
  double pad_scale() const { return kGrowth ? scale_at(t_rebase) : 1.0; }
  void wrap(Vec<D>& r) const {  // into [0, L) on periodic axes
    for (int a = 0; a < D; ++a)
      if (w.inv_period[a] != 0.0) r[a] -= w.L[a] * std::floor(r[a] * w.inv_period[a]);
  }
  void sort_by_cell();
  double median_fall() const;
  bool drift_on() const { return kGravity && w.drift && w.inv_period[1] == 0.0; }
  double reach_gap(const Face& F, double c_y, double pad) const;
  double face_reach_time(int i, double c_y) const;
  void thermostat();
  void check_collapse();  // every 2^22 events: is simulated time still advancing?
  double stuck_check_time_ = -1.0;
};

}  // namespace chute
