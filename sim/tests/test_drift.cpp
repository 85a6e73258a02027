// Drifting neighbour cubes (World::drift, scene key run.drift), D = 2 and 3: the cubes move along
// y at the median fall speed, which changes the bookkeeping and nothing of the physics.
//   1. An elastic block falling onto the floor of a closed box (many collisions, cube exits and
//      face approaches of drifting cubes, new drifts with and without a rebase): E_kin + E_pot is
//      conserved to 1e-9, no overlap, every grain inside the walls, and the falling block costs
//      fewer cube exits than with cubes at rest.
//   2. The same start with cubes drifting and at rest: the same events, so the states agree to
//      round-off amplified by the collisions (1e-9 after 3 time units).
//   3. Resumed from the image of a rebase (a checkpoint), the run continues bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/engine.hpp"
#include "core/rng.hpp"
#include "helpers.hpp"

using namespace chute;
using namespace chute::test;

namespace {

// A block of grains (radius 1, spacing 2.5) in the upper part of a closed elastic box, falling at
// -10 sqrt(g a) with a random spread of 1 in each component.
template <int D>
State<D> falling_block(const Vec<D>& L) {
  Grains<D> g;
  int k = 0;
  const int per_row = static_cast<int>((L[0] - 2.0) / 2.5);
  const int rows = D == 3 ? per_row : 1;
  for (double y = 0.5 * L[1]; y < L[1] - 2.0; y += 2.5)
    for (int x = 0; x < per_row; ++x)
      for (int z = 0; z < rows; ++z) {
        Vec<D> r, v;
        r[0] = 1.5 + 2.5 * x;
        r[1] = y;
        if constexpr (D == 3) r[2] = 1.5 + 2.5 * z;
        for (int a = 0; a < D; ++a)
          v[a] = 2.0 * uniform(7, Stream::velocity, k, static_cast<std::uint64_t>(a)) - 1.0;
        v[1] -= 10.0;
        g.add(r, v, 1.0);
        ++k;
      }
  return g.s;
}

template <int D>
World<D> tall_box(bool drift) {
  Vec<D> L = Vec<D>::Constant(D == 2 ? 40.0 : 16.0);
  L[1] = 120.0;
  World<D> w = box_world<D>(L);
  w.g = 1.0;
  w.drift = drift;
  w.rebase_every = 6.0;  // new drifts from the state at t = 5 and 11 (redrift), 6 (rebase)
  return w;
}

template <int D>
double energy(const State<D>& s, double g) {
  double e = kinetic(s);
  for (int i = 0; i < s.size(); ++i) e += s.mass[i] * g * s.r[i][1];
  return e;
}

struct Run {
  double de = 0.0;  // largest |E / E0 - 1| over the samples
  int outside = 0;  // grains past a wall by more than 1e-9
  Counters c;
};

template <int D>
Run fall(bool drift, double T) {
  const World<D> w = tall_box<D>(drift);
  const State<D> s0 = falling_block<D>(w.L);
  const double e0 = energy(s0, w.g);
  Engine<D, Mode::gravity> e(w, s0);
  Run r;
  for (double t = 0.5; t <= T; t += 0.5) {
    e.run_until(t);
    const State<D> s = e.state();
    r.de = std::max(r.de, std::abs(energy(s, w.g) / e0 - 1.0));
    for (int i = 0; i < s.size(); ++i)
      for (int a = 0; a < D; ++a)
        if (s.r[i][a] < s.radius[i] - 1e-9 || s.r[i][a] > w.L[a] - s.radius[i] + 1e-9) ++r.outside;
  }
  r.c = e.counters;
  return r;
}

template <int D>
void block_falls() {
  const double T = 12.0;  // the block lands at t ~ 3-5 and splashes
  const Run fixed = fall<D>(false, T), drifting = fall<D>(true, T);
  std::printf(
      "D = %d: cubes at rest: %lld collisions, %lld cube exits, max |dE/E| %.3g; drifting: %lld "
      "collisions, %lld cube exits, max |dE/E| %.3g, max overlap %.3g\n",
      D, fixed.c.collisions, fixed.c.cube_exits, fixed.de, drifting.c.collisions,
      drifting.c.cube_exits, drifting.de, drifting.c.max_overlap);
  EXPECT_GT(drifting.c.collisions, 10000);
  EXPECT_LT(drifting.de, 1e-9);
  EXPECT_LT(fixed.de, 1e-9);
  EXPECT_EQ(drifting.outside, 0);
  EXPECT_LT(drifting.c.max_overlap, 1e-9);
  EXPECT_EQ(drifting.c.rebases, 2);
  EXPECT_LT(drifting.c.cube_exits, fixed.c.cube_exits);
}

TEST(Drift, FallingBlockKeepsItsEnergy2D) { block_falls<2>(); }
TEST(Drift, FallingBlockKeepsItsEnergy3D) { block_falls<3>(); }

// Cubes are bookkeeping: with them drifting or at rest the block makes the same collisions, and
// the states differ only by round-off, which the collisions amplify.
template <int D>
void same_trajectory() {
  const double T = 3.0;
  State<D> s[2];
  long long collisions[2];
  for (int k = 0; k < 2; ++k) {
    const World<D> w = tall_box<D>(k == 1);
    Engine<D, Mode::gravity> e(w, falling_block<D>(w.L));
    e.run_until(T);
    s[k] = e.state();
    collisions[k] = e.counters.collisions;
  }
  double dr = 0.0;
  for (int i = 0; i < s[0].size(); ++i) dr = std::max(dr, (s[1].r[i] - s[0].r[i]).norm());
  std::printf(
      "D = %d: %lld and %lld collisions to t = %g, largest distance between the states %.3g\n", D,
      collisions[0], collisions[1], T, dr);
  EXPECT_EQ(collisions[0], collisions[1]);
  EXPECT_LT(dr, 1e-9);
}

TEST(Drift, SameTrajectoryAsCubesAtRest2D) { same_trajectory<2>(); }
TEST(Drift, SameTrajectoryAsCubesAtRest3D) { same_trajectory<3>(); }

// A run resumed from the image of a rebase (what a checkpoint stores) continues bit for bit, new
// drifts included: rebases at 6, new drifts at 5 and 11.
template <int D>
void resume_is_exact() {
  const World<D> w = tall_box<D>(true);
  Engine<D, Mode::gravity> e(w, falling_block<D>(w.L));
  EngineImage<D> im;
  e.on_rebase([&] { im = e.image(); });
  e.run_until(12.0);
  Engine<D, Mode::gravity> resumed(w, im);
  resumed.run_until(12.0);
  const State<D> a = e.state(), b = resumed.state();
  int differ = 0;
  for (int i = 0; i < a.size(); ++i) differ += a.r[i] != b.r[i] || a.v[i] != b.v[i];
  std::printf("D = %d: resumed at t = 6, %d of %d grains differ at t = 12 (%lld events)\n", D,
              differ, a.size(), e.counters.events);
  EXPECT_EQ(e.counters.rebases, 2);
  EXPECT_EQ(differ, 0);
  EXPECT_EQ(resumed.counters.events, e.counters.events);
}

TEST(Drift, ResumedFromARebaseImageIsExact2D) { resume_is_exact<2>(); }
TEST(Drift, ResumedFromARebaseImageIsExact3D) { resume_is_exact<3>(); }

}  // namespace
