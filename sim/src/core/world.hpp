// What an engine is built from: the box and its faces, the laws, and the grains' state.
// Built once from a Scene (io/build.hpp); the engine never reads the scene itself. The counters:
// core/counters.hpp.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/counters.hpp"
#include "core/error.hpp"
#include "core/restitution.hpp"
#include "core/vec.hpp"
#include "core/walls.hpp"

namespace chute {

enum class Mode { free, gravity, growth };

template <int D>
struct World {
  Vec<D> L = Vec<D>::Ones();
  Vec<D> inv_period = Vec<D>::Zero();  // 1/L on periodic axes, 0 elsewhere
  std::vector<Face> faces;             // the non-periodic faces
  double g = 0.0;                      // gravity along -y
  double sleep_speed = 0.0;            // rest rule of grains on grains (0 = off)
  double wake_speed = 0.0;             // approach speed that wakes a sleeping grain
  Restitution law;                     // grain-grain restitution
  double tc = 0.0;                     // TC model window (0 = off)
  double h = 0.4;                      // neighbour cube half-width
  bool drift = false;  // gravity, y not periodic: cubes drift at the median v_y (set per resync)
  double gamma = 0.0;  // growth rate of the radius scale (preparation only)
  double scale = 1.0;  // radius scale at t = 0 (preparation only)
  double temperature = 1.0;  // thermostat during growth
  std::uint64_t seed = 1;
  double rebase_every = 100.0;
  double overlap_tolerance = 1e-9;
  double entry_retry = 0.05;  // sieve's waiting line: time between entry attempts
  // Parameters of effects without a field of their own, by name ("effect.key"): an effect reads
  // its own with param() (the example effect of docs/adding-an-effect.md, built in its test).
  std::vector<std::pair<std::string, double>> params;
  double param(std::string_view key) const {
    for (const auto &[k, v] : params)
      if (k == key) return v;
    throw InputError("the world has no parameter '" + std::string(key) + "'");
  }
};

template <int D>
struct State {
  std::vector<Vec<D>> r, v;
  std::vector<double> radius, mass;
  std::vector<std::uint8_t> waiting;  // 1: in the sieve's waiting line (empty: none waiting)
  int size() const { return static_cast<int>(r.size()); }
  bool in_box(int i) const { return waiting.empty() || !waiting[i]; }
};

// One grain-grain collision as observers see it: q is the unit normal from i to j, the impulse on
// i is -impulse q and on j +impulse q; ri, rj the centres (rj the image of j nearest ri).
struct PairHit {
  double t;
  int i, j;
  double impulse;
  const double *q, *ri, *rj;
  double Ri, Rj;
};

// One face hit: face = 2 axis + side; dp the momentum the face took, m (v_before - v_after)
// (zero when the sieve let the grain through); r the grain's centre at the hit.
struct FaceHit {
  double t;
  int i, face;
  bool transmitted;
  const double *dp, *r;
};

// Receives events from the engine (the raw log, observers). Only sinks a scene names exist.
struct EventSink {
  virtual ~EventSink() = default;
  virtual void pair(const PairHit &) {}
  virtual void face(const FaceHit &) {}
};

}  // namespace chute
