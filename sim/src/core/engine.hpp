// The engine: grains moving between events under the effects of a world. Built from a World and
// a State (or the image of a rebased engine), it is assembled from the effects that world has
// (effects/assembly.hpp): the event loop (core/loop.hpp) reaches each effect through the hooks of
// core/effect.hpp and is compiled without the optional effects the world lacks (pair law, TC,
// sieve and waiting line, rest rule; the stateless face responses are always there). This handle
// owns the assembly: one virtual call per run_until(), none per event.
#pragma once
#include <array>
#include <functional>
#include <memory>

#include "core/engine_image.hpp"
#include "core/world.hpp"

namespace chute {

template <int D, Mode M>
class Kernel;

template <int D, Mode M>
class Engine {
  std::unique_ptr<Kernel<D, M>> k_;  // first: counters and tally refer into it

 public:
  Engine(const World<D>& w, const State<D>& s);
  // Resumes from an image taken by image(): the same continuation as the engine it came from.
  Engine(const World<D>& w, const EngineImage<D>& im) requires(M != Mode::growth);
  Engine(Engine&&) noexcept = default;
  ~Engine();

  // Process events up to absolute time t; on return every grain is at t.
  void run_until(double t);
  double time() const;
  State<D> state() const;
  // The engine right after a clock rebase; call it only from the rebase hook.
  EngineImage<D> image() const;
  // Called after every clock rebase but the first (at construction), inside run_until().
  void on_rebase(std::function<void()> hook);
  // Adds a hook called every 2^16 events inside run_until() (progress, watchdogs: stalls,
  // signals; the engine's own first: inelastic collapse, more than 1e7 events per grain per time
  // unit, throws InvariantError). A hook may call rebase_now() and then image(), and may throw to
  // end the run.
  void on_tick(std::function<void()> hook);
  void rebase_now();
  // Deliver pair collisions and/or face hits to `sink` from now on.
  void add_sink(EventSink* sink, bool pairs, bool faces);
  // Grains in the sieve's waiting line, now and integrated over time since construction: their
  // number (grain x time) or, with by_mass, their mass (M x time).
  int waiting() const;
  double waiting_integral(bool by_mass = false) const;

  Counters& counters;
  std::array<FaceTally, 6>& tally;  // indexed 2 * axis + side
};

}  // namespace chute
