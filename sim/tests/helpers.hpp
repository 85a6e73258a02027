// Small builders for tests: a box World with chosen faces, a State from explicit grains,
// and a World/State pair from a committed test scene.
#pragma once
#include <string>
#include <vector>

#include "core/engine.hpp"
#include "core/prepare.hpp"
#include "io/build.hpp"
#include "io/scene.hpp"

namespace chute::test {

// Box of size L; every non-periodic axis gets reflecting elastic faces.
template <int D>
World<D> box_world(const Vec<D>& L, std::vector<bool> periodic = {}) {
  World<D> w;
  w.L = L;
  periodic.resize(D, false);
  for (int a = 0; a < D; ++a) {
    if (periodic[a])
      w.inv_period[a] = 1.0 / L[a];
    else
      for (int side = 0; side < 2; ++side) {
        Face f;
        f.axis = a;
        f.side = side;
        w.faces.push_back(f);
      }
  }
  return w;
}

template <int D>
Face& face(World<D>& w, int axis, int side) {
  for (Face& f : w.faces)
    if (f.axis == axis && f.side == side) return f;
  throw std::runtime_error("no such face");
}

template <int D>
struct Grains {
  State<D> s;
  Grains& add(const Vec<D>& r, const Vec<D>& v, double radius, double mass = -1.0) {
    s.r.push_back(r);
    s.v.push_back(v);
    s.radius.push_back(radius);
    s.mass.push_back(mass > 0.0 ? mass : std::pow(radius, D));
    return *this;
  }
};

// Side of the cube holding n grains of radius 1 at packing fraction phi.
template <int D>
double box_side(int n, double phi) {
  return std::pow(n * grain_volume<D>(1.0) / phi, 1.0 / D);
}

template <int D>
World<D> periodic_world(double side, double h, std::uint64_t seed) {
  World<D> w;
  w.L = Vec<D>::Constant(side);
  w.inv_period = Vec<D>::Constant(1.0 / side);
  w.h = h;
  w.seed = seed;
  return w;
}

// Monodisperse grains (a = 1, m = 1) at kT = 1, placed at random and grown (Lubachevsky-Stillinger)
// to the world's packing fraction.
template <int D>
State<D> gas(int n, const World<D>& w) {
  GrainsSpec g;
  g.count = n;
  g.placement = "grow";
  return prepare_grains<D>(g, w, "test gas");
}

template <int D>
double kinetic(const State<D>& s) {
  double k = 0.0;
  for (int i = 0; i < s.size(); ++i) k += 0.5 * s.mass[i] * s.v[i].squaredNorm();
  return k;
}

// Total momentum along y, sum of m v_y.
template <int D>
double momentum_y(const State<D>& s) {
  double p = 0.0;
  for (int i = 0; i < s.size(); ++i) p += s.mass[i] * s.v[i][1];
  return p;
}

inline std::string scene_path(const std::string& name) {
  return std::string(CHUTE_SOURCE_DIR) + "/sim/scenes/" + name;
}

}  // namespace chute::test
