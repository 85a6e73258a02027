// Hazards (docs/model.md, "Numerical hazards") and analytic cases on hand-made states: head-on
// restitution, the dropped ball's collapse time, the Zeno floor, the TC model, touching triples,
// lossy walls.
#include <gtest/gtest.h>

#include <cmath>

#include "helpers.hpp"

namespace chute {
namespace {

using test::box_world;
using test::face;
using test::Grains;

template <int D>
Vec<D> vec(double x, double y, double z = 5.0) {
  Vec<D> v;
  v[0] = x;
  v[1] = y;
  if constexpr (D == 3) v[2] = z;
  return v;
}

// Eq. 1 along x: v1' = v1 - (1 + mu) m2/(m1 + m2) (v1 - v2), v2' = v2 + (1 + mu) m1/(m1 + m2) (v1 -
// v2).
template <int D>
void head_on(const Restitution& law) {
  World<D> w = box_world<D>(Vec<D>::Constant(20.0));
  w.law = law;
  const double m1 = 1.0, m2 = 3.375, v1 = 0.7, v2 = -0.4;
  Grains<D> g;
  g.add(vec<D>(6.0, 10.0), vec<D>(v1, 0.0, 0.0), 1.0, m1)
      .add(vec<D>(10.0, 10.0), vec<D>(v2, 0.0, 0.0), 1.5, m2);
  Engine<D, Mode::free> e(w, g.s);
  e.run_until(3.0);
  ASSERT_EQ(e.counters.collisions, 1);
  const double mu = law(v1 - v2);
  const State<D> s = e.state();
  EXPECT_NEAR(s.v[0][0], v1 - (1 + mu) * m2 / (m1 + m2) * (v1 - v2), 1e-14);
  EXPECT_NEAR(s.v[1][0], v2 + (1 + mu) * m1 / (m1 + m2) * (v1 - v2), 1e-14);
  EXPECT_NEAR(m1 * s.v[0][0] + m2 * s.v[1][0], m1 * v1 + m2 * v2, 1e-14);
}

TEST(Hazards, HeadOnConstantAndVelocityDependent) {
  Restitution c;
  c.law = LawKind::constant;
  c.mu_const = 0.8;
  Restitution vd;
  vd.law = LawKind::velocity_dependent;
  vd.mu0 = 0.9;
  vd.v0 = std::sqrt(2.0);
  EXPECT_NEAR(vd(1.1), 1.0 - 0.1 * std::pow(1.1 / std::sqrt(2.0), 0.7), 1e-15);
  EXPECT_EQ(vd(2.0), 0.9);
  head_on<2>(c);
  head_on<3>(c);
  head_on<2>(vd);
  head_on<3>(vd);
}

// A ball dropped from rest at height h0 on a floor with constant mu: t* = t0 + (2 v0/g) mu/(1 -
// mu), t0 = sqrt(2 h0/g), v0 = g t0. It must come to rest at t* (rest rule), never tunnel or hang.
template <int D>
void dropped_ball() {
  World<D> w = box_world<D>(Vec<D>::Constant(10.0));
  w.g = 1.0;
  Face& floor = face(w, 1, 0);
  floor.law.law = LawKind::constant;
  floor.law.mu_const = 0.9;
  floor.rest_speed = 1e-7;
  Grains<D> g;
  g.add(vec<D>(5.0, 5.0), Vec<D>::Zero(), 1.0);
  const double t0 = std::sqrt(2.0 * 4.0), tstar = t0 + 2.0 * t0 * 0.9 / 0.1;
  Engine<D, Mode::gravity> e(w, g.s);
  e.run_until(tstar - 1e-5);
  EXPECT_EQ(e.counters.rests, 0);
  EXPECT_GT(e.state().r[0][1], 1.0);
  e.run_until(tstar + 1e-5);
  EXPECT_EQ(e.counters.rests, 1);
  // bounces until v_out <= 1e-7: n = ceil(log(1e-7 / v0) / log(0.9))
  EXPECT_NEAR(e.counters.face_hits, std::ceil(std::log(1e-7 / t0) / std::log(0.9)), 1);
  e.run_until(tstar + 100.0);
  const State<D> s = e.state();
  EXPECT_EQ(s.r[0][1], 1.0);
  EXPECT_EQ(s.v[0][1], 0.0);
  EXPECT_EQ(e.counters.rests, 1);
}

TEST(Hazards, DroppedBallReachesCollapseTime2D) { dropped_ball<2>(); }
TEST(Hazards, DroppedBallReachesCollapseTime3D) { dropped_ball<3>(); }

// The paper's mu(v) floor: 1 - mu ~ v^0.7, still infinitely many bounces in finite time (Zeno).
// The rest rule ends it; the rest time matches the sum of flight times of v_{k+1} = mu(v_k) v_k.
template <int D>
void zeno_floor() {
  World<D> w = box_world<D>(Vec<D>::Constant(10.0));
  w.g = 1.0;
  Face& floor = face(w, 1, 0);
  floor.law.law = LawKind::velocity_dependent;
  floor.law.mu0 = 0.9;
  floor.law.v0 = std::sqrt(2.0);
  floor.rest_speed = 1e-5;
  long double v = 1.0, t = 1.0;  // dropped from height 1/2: impact speed 1 at t = 1
  long long bounces = 0;
  while (true) {
    v *= floor.law(static_cast<double>(v));
    ++bounces;
    if (v <= 1e-5) break;
    t += 2.0L * v;
  }
  Grains<D> g;
  g.add(vec<D>(5.0, 1.5), Vec<D>::Zero(), 1.0);
  Engine<D, Mode::gravity> e(w, g.s);
  e.run_until(static_cast<double>(t) - 1e-6);
  EXPECT_EQ(e.counters.rests, 0);
  e.run_until(static_cast<double>(t) + 1e-6);
  EXPECT_EQ(e.counters.rests, 1);
  EXPECT_NEAR(e.counters.face_hits, bounces, 2);
  const long long hits = e.counters.face_hits;
  e.run_until(static_cast<double>(t) + 10.0);
  EXPECT_EQ(e.counters.face_hits, hits);  // resting: no further bounces
  std::printf("Zeno floor (D=%d): %lld bounces, comes to rest at t = %.9Lf\n", D, bounces, t);
}

TEST(Hazards, ZenoFloorWithPaperLawComesToRest2D) { zeno_floor<2>(); }
TEST(Hazards, ZenoFloorWithPaperLawComesToRest3D) { zeno_floor<3>(); }

// Newton's cradle: A moves into B touching C. Binary collisions in sequence give (0, 0, v);
// two grains hitting a middle one at the same instant resolve lower index first: (-v, 0, v).
template <int D>
void touching_triples() {
  World<D> w = box_world<D>(Vec<D>::Constant(30.0));
  {
    Grains<D> g;
    g.add(vec<D>(5.0, 10.0), vec<D>(1.0, 0.0, 0.0), 1.0)
        .add(vec<D>(10.0, 10.0), Vec<D>::Zero(), 1.0)
        .add(vec<D>(12.0, 10.0), Vec<D>::Zero(), 1.0);
    Engine<D, Mode::free> e(w, g.s);
    e.run_until(4.0);
    const State<D> s = e.state();
    EXPECT_EQ(e.counters.collisions, 2);
    EXPECT_NEAR(s.v[0][0], 0.0, 1e-15);
    EXPECT_NEAR(s.v[1][0], 0.0, 1e-15);
    EXPECT_NEAR(s.v[2][0], 1.0, 1e-15);
  }
  Grains<D> g;
  g.add(vec<D>(6.0, 10.0), vec<D>(1.0, 0.0, 0.0), 1.0)
      .add(vec<D>(10.0, 10.0), Vec<D>::Zero(), 1.0)
      .add(vec<D>(14.0, 10.0), vec<D>(-1.0, 0.0, 0.0), 1.0);
  Engine<D, Mode::free> e(w, g.s), again(w, g.s);
  e.run_until(3.0);
  again.run_until(3.0);
  const State<D> s = e.state(), s2 = again.state();
  EXPECT_EQ(e.counters.collisions, 3);
  EXPECT_NEAR(s.v[0][0], -1.0, 1e-15);
  EXPECT_NEAR(s.v[1][0], 0.0, 1e-15);
  EXPECT_NEAR(s.v[2][0], 1.0, 1e-15);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(s.r[i], s2.r[i]);  // deterministic to the bit
}

TEST(Hazards, TouchingTriplesResolveDeterministically2D) { touching_triples<2>(); }
TEST(Hazards, TouchingTriplesResolveDeterministically3D) { touching_triples<3>(); }

// Lossy side wall: v_x -> -v_x, v_y -> 0.9 v_y; the wall takes m (v_before - v_after) exactly.
template <int D>
void lossy_wall() {
  World<D> w = box_world<D>(Vec<D>::Constant(10.0));
  Face& left = face(w, 0, 0);
  left.kind = WallKind::lossy;
  left.loss = 0.1;
  Grains<D> g;
  const Vec<D> v = vec<D>(-0.6, -0.8, 0.0);
  g.add(vec<D>(3.0, 8.0), v, 1.0, 2.0);
  Engine<D, Mode::free> e(w, g.s);
  e.run_until(5.0);
  ASSERT_EQ(e.tally[0].hits, 1);
  const State<D> s = e.state();
  EXPECT_DOUBLE_EQ(s.v[0][0], 0.6);
  EXPECT_DOUBLE_EQ(s.v[0][1], -0.72);
  EXPECT_DOUBLE_EQ(e.tally[0].momentum[0], 2.0 * (-0.6 - 0.6));
  EXPECT_NEAR(e.tally[0].momentum[1], 2.0 * (-0.8 + 0.72), 1e-15);
  // kinetic energy lost equals the loss in v_y^2 only
  EXPECT_NEAR(s.v[0].squaredNorm(), 0.36 + 0.72 * 0.72, 1e-15);
}

TEST(Hazards, LossyWallTakesTheLostMomentum2D) { lossy_wall<2>(); }
TEST(Hazards, LossyWallTakesTheLostMomentum3D) { lossy_wall<3>(); }

// TC model (Luding & McNamara): a collision is elastic if either grain collided within t_c.
// Two grains on an elastic floor with mu = 0.5 between them collapse (infinitely many collisions
// in finite time): without TC the run stops with a diagnostic; with t_c = 1e-5 it finishes.
template <int D>
Engine<D, Mode::gravity> collapsing_pair(double tc) {
  World<D> w = box_world<D>(Vec<D>::Constant(10.0));
  w.g = 1.0;
  w.law.law = LawKind::constant;
  w.law.mu_const = 0.5;
  w.tc = tc;
  Grains<D> g;
  g.add(vec<D>(5.0, 1.5), Vec<D>::Zero(), 1.0).add(vec<D>(5.0, 4.0), Vec<D>::Zero(), 1.0);
  return Engine<D, Mode::gravity>(w, g.s);
}

template <int D>
void tc_model() {
  Engine<D, Mode::gravity> bare = collapsing_pair<D>(0.0);
  EXPECT_THROW(bare.run_until(20.0), InvariantError);
  Engine<D, Mode::gravity> e = collapsing_pair<D>(1e-5);
  e.run_until(20.0);
  const State<D> s = e.state();
  EXPECT_GT(e.counters.tc_elastic, 0);
  EXPECT_LE(e.counters.max_overlap, 1e-9);
  EXPECT_GE(s.r[1][1] - s.r[0][1], 2.0 - 1e-9);
  EXPECT_GE(s.r[0][1], 1.0);
  std::printf(
      "TC model (D=%d): without TC stopped at t = %.6f; with t_c = 1e-5: %lld collisions, "
      "%lld made elastic, finished at t = %.1f\n",
      D, bare.time(), e.counters.collisions, e.counters.tc_elastic, e.time());
}

TEST(Hazards, TcModelEndsInelasticCollapse2D) { tc_model<2>(); }
TEST(Hazards, TcModelEndsInelasticCollapse3D) { tc_model<3>(); }

}  // namespace
}  // namespace chute
