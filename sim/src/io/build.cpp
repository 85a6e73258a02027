// Scene -> World: periodic axes, the faces of the others, laws, gravity, run parameters; the one
// place where the scene's specs become the engine's parts. Scene -> State: explicit grains as
// given; otherwise see core/prepare.hpp.
#include "io/build.hpp"

#include "core/prepare.hpp"

namespace chute {
namespace {

Restitution law_of(const RestitutionSpec& s) {
  return {s.law, s.mu, s.mu0, s.v0, s.exponent, s.elastic_below};
}

Face face_of(const WallSpec& w, int axis, int side) {
  Face f;
  f.kind = w.kind;
  f.axis = axis;
  f.side = side;
  f.loss = w.kind == WallKind::lossy ? w.loss : 0.0;
  f.p = w.kind == WallKind::sieve ? w.p : 1.0;
  f.drop = w.kind == WallKind::sieve ? w.drop : 0.0;
  f.entry_depth = w.kind == WallKind::sieve ? w.entry_depth : 0.0;
  f.reentry = w.reentry;
  f.rest_speed = w.rest_speed;
  if (w.restitution) f.law = law_of(*w.restitution);
  return f;
}

}  // namespace

bool axis_periodic(const Scene& s, int axis) {
  return s.walls[axis][0].kind == WallKind::periodic && s.walls[axis][1].kind == WallKind::periodic;
}

template <int D>
World<D> build_world(const Scene& s) {
  World<D> w;
  for (int a = 0; a < D; ++a) {
    w.L[a] = s.box[a];
    if (axis_periodic(s, a))
      w.inv_period[a] = 1.0 / s.box[a];
    else
      for (int side = 0; side < 2; ++side) w.faces.push_back(face_of(s.walls[a][side], a, side));
  }
  w.g = s.has_gravity ? s.g : 0.0;
  w.sleep_speed = s.has_gravity ? s.sleep_speed : 0.0;
  w.wake_speed = s.wake_speed;
  w.law = law_of(s.restitution);
  w.tc = s.restitution.tc.value_or(0.0);
  const double a_ref = s.grains ? s.grains->radius : 1.0;
  w.h = s.run.shell * a_ref;
  w.drift = s.run.drift;
  w.seed = s.run.seed;
  w.rebase_every = s.run.rebase_every;
  w.overlap_tolerance = s.run.overlap_tolerance * a_ref;
  if (s.grains) w.temperature = s.grains->temperature;
  return w;
}

template <int D>
State<D> initial_state(const Scene& s, const World<D>& w) {
  if (!s.grains) {
    State<D> st;
    for (const ExplicitGrain& g : s.grain_list) {
      Vec<D> r, v;
      for (int a = 0; a < D; ++a) {
        r[a] = g.position[a];
        v[a] = g.velocity[a];
      }
      st.r.push_back(r);
      st.v.push_back(v);
      st.radius.push_back(g.radius);
      st.mass.push_back(std::pow(g.radius, D));
      if (g.waiting) st.waiting.resize(st.r.size(), 0), st.waiting.back() = 1;
    }
    if (!st.waiting.empty()) st.waiting.resize(st.r.size(), 0);
    return st;
  }
  return prepare_grains<D>(*s.grains, w, s.file);
}

template World<2> build_world<2>(const Scene&);
template World<3> build_world<3>(const Scene&);
template State<2> initial_state<2>(const Scene&, const World<2>&);
template State<3> initial_state<3>(const Scene&, const World<3>&);

}  // namespace chute
