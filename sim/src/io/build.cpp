// Scene -> World: periodic axes, the faces of the others, laws, gravity, run parameters.
// Scene -> State: explicit grains as given; otherwise see core/prepare.hpp.
#include "io/build.hpp"

#include "core/prepare.hpp"

namespace chute {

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
      for (int side = 0; side < 2; ++side) w.faces.push_back(make_face(s.walls[a][side], a, side));
  }
  w.g = s.has_gravity ? s.g : 0.0;
  w.sleep_speed = s.has_gravity ? s.sleep_speed : 0.0;
  w.wake_speed = s.wake_speed;
  w.law = Restitution::from(s.restitution);
  w.tc = s.restitution.tc.value_or(0.0);
  const double a_ref = s.grains ? s.grains->radius : 1.0;
  w.h = s.run.shell * a_ref;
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
