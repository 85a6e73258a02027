// The sieve's waiting line, D = 2 and 3: a transmitted grain re-enters at its own spot below the
// lid with its velocity (or the drop's speed), or in a lower layer of the entry band, waits while
// no spot is free and enters at the first retry after one clears; grains in the box plus grains
// waiting are N at every rebase; and at the paper's chute sizes the reflected fraction of bottom
// arrivals is p.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "helpers.hpp"

namespace chute {
namespace {

// A column 2.2a wide and 20a tall (one entry spot) under g = 1, closed by a sieve that lets every
// grain through (p = 0), with the given re-entry drop and entry band.
template <int D>
World<D> narrow_column(double drop = 0.0, double entry_depth = 0.0) {
  Vec<D> L = Vec<D>::Constant(2.2);
  L[1] = 20.0;
  World<D> w = test::box_world<D>(L);
  w.g = 1.0;
  Face& sieve = test::face(w, 1, 0);
  sieve.kind = WallKind::sieve;
  sieve.p = 0.0;
  sieve.drop = drop;
  sieve.entry_depth = entry_depth;
  return w;
}

// Grain A at rest on the only entry spot (y = L - 1), grain B falling at v_y = -1 from 1e-3 above
// the sieve: B is transmitted at t_b = -1 + sqrt(1 + 2e-3) (1e-3 = t + t^2 / 2).
template <int D>
State<D> blocked_spot() {
  test::Grains<D> g;
  Vec<D> ra = Vec<D>::Constant(1.1), rb = ra, vb = Vec<D>::Zero();
  ra[1] = 19.0;
  rb[1] = 1.0 + 1e-3;
  vb[1] = -1.0;
  g.add(ra, Vec<D>::Zero(), 1.0).add(rb, vb, 1.0);
  return g.s;
}

// In the narrow column a grain transmitted at t = 0 enters at once with its
// velocity (drop = 0) or with v_y = -sqrt(v_y^2 + 2 g drop), at x (and z) kept, y = L - R.
template <int D>
void reenters_at_its_spot(double drop) {
  const World<D> w = narrow_column<D>(drop);
  test::Grains<D> g;
  Vec<D> r = Vec<D>::Constant(1.05), v = Vec<D>::Zero();
  r[1] = 1.0 + 1e-3;
  v[1] = -2.0;
  g.add(r, v, 1.0);
  Engine<D, Mode::gravity> e(w, g.s);
  const double t_hit = -2.0 + std::sqrt(4.0 + 2.0 * 1e-3);  // 1e-3 = 2 t + t^2 / 2
  const double v_hit = -2.0 - t_hit, v_in = -std::sqrt(v_hit * v_hit + 2.0 * drop);
  const double t = 0.01;
  e.run_until(t);
  ASSERT_EQ(e.tally[2].transmitted, 1);
  ASSERT_EQ(e.waiting(), 0);
  const State<D> s = e.state();
  const double dt = t - t_hit;
  EXPECT_NEAR(s.v[0][1], v_in - dt, 1e-12);
  EXPECT_NEAR(s.r[0][1], 19.0 + v_in * dt - 0.5 * dt * dt, 1e-12);
  EXPECT_EQ(s.r[0][0], 1.05);
  EXPECT_NEAR(e.counters.feed_momentum, v_in - v_hit, 1e-12);
}

TEST(Sieve, ReentersAtItsSpotWithItsVelocity2D) { reenters_at_its_spot<2>(0.0); }
TEST(Sieve, ReentersAtItsSpotWithItsVelocity3D) { reenters_at_its_spot<3>(0.0); }
TEST(Sieve, ReentersWithTheDropsSpeed2D) { reenters_at_its_spot<2>(50.0); }
TEST(Sieve, ReentersWithTheDropsSpeed3D) { reenters_at_its_spot<3>(50.0); }

// Grain A starts at rest at the only entry spot (y = L - 1); grain B is transmitted at t_b, waits,
// and enters at the first retry t_b + k retry at which A has fallen 2a: L - 1 - y_A = t^2 / 2 >= 2,
// i.e. t >= 2. Until then B is in the line, flagged in the state, and out of the profiles' way.
template <int D>
void waits_until_its_spot_is_free() {
  const World<D> w = narrow_column<D>();
  Engine<D, Mode::gravity> e(w, blocked_spot<D>());
  const double t_b = -1.0 + std::sqrt(1.0 + 2.0 * 1e-3);  // 1e-3 = t + t^2 / 2
  const int k = static_cast<int>(std::ceil((2.0 - t_b) / w.entry_retry));
  const double t_in = t_b + k * w.entry_retry;
  e.run_until(t_in - 1e-9);
  ASSERT_EQ(e.waiting(), 1);
  const State<D> s = e.state();
  ASSERT_EQ(s.waiting.size(), 2u);
  EXPECT_EQ(s.waiting[1], 1);
  EXPECT_EQ(s.r[1][1], 19.0);
  EXPECT_EQ(e.counters.entry_retries, k);  // the attempt at t_b and k - 1 retries failed
  e.run_until(t_in + 1e-9);
  EXPECT_EQ(e.waiting(), 0);
  EXPECT_EQ(e.counters.reentries, 1);
  EXPECT_NEAR(e.state().r[1][1], 19.0, 1e-6);
  EXPECT_GT(e.counters.waiting_time, t_in - t_b - 1e-9);
  EXPECT_LT(e.counters.waiting_time, t_in - t_b + 1e-9);
}

TEST(Sieve, WaitsUntilItsSpotIsFree2D) { waits_until_its_spot_is_free<2>(); }
TEST(Sieve, WaitsUntilItsSpotIsFree3D) { waits_until_its_spot_is_free<3>(); }

// With entry_depth = 2a the layer below the lid's is open to the line: B, whose spot at the lid
// is taken by A, enters at once one largest diameter lower (y = L - 1 - 2), keeping its velocity.
template <int D>
void enters_a_lower_layer() {
  const World<D> w = narrow_column<D>(0.0, 2.0);
  Engine<D, Mode::gravity> e(w, blocked_spot<D>());
  const double t_b = -1.0 + std::sqrt(1.0 + 2.0 * 1e-3), t = t_b + 0.01;
  e.run_until(t);
  ASSERT_EQ(e.waiting(), 0);
  ASSERT_EQ(e.counters.reentries, 1);
  const State<D> s = e.state();
  const double dt = t - t_b, v_in = -1.0 - t_b;
  EXPECT_NEAR(s.r[1][1], 17.0 + v_in * dt - 0.5 * dt * dt, 1e-9);
  EXPECT_NEAR(s.v[1][1], v_in - dt, 1e-12);
}

TEST(Sieve, EntersALowerLayerWhenTheLidsIsTaken2D) { enters_a_lower_layer<2>(); }
TEST(Sieve, EntersALowerLayerWhenTheLidsIsTaken3D) { enters_a_lower_layer<3>(); }

// A chute of the paper's size, run from its prepared state: at every rebase the image holds N
// grains and the waiting ones are those the engine counts; the reflected fraction of bottom
// arrivals, hits / (hits + transmitted), is p within 3 binomial standard errors.
template <int D>
void paper_size_sieve(const std::string& scene, const std::vector<std::string>& sets) {
  const Scene sc = parse_scene(test::scene_path(scene), sets);
  const World<D> w = build_world<D>(sc);
  const State<D> start = initial_state<D>(sc, w);
  Engine<D, Mode::gravity> e(w, start);
  int rebases = 0, bad = 0;
  e.on_rebase([&] {
    const EngineImage<D> im = e.image();
    const long waiting = std::count(im.resting.begin(), im.resting.end(), std::uint8_t{2});
    ++rebases;
    if (im.size() != start.size() || waiting != e.waiting()) ++bad;
  });
  e.run_until(sc.run.warmup + sc.run.duration);
  const FaceTally& b = e.tally[2];
  const double arrivals = static_cast<double>(b.hits + b.transmitted), p = w.faces[2].p;
  const double se = std::sqrt(p * (1.0 - p) / arrivals);
  std::printf(
      "%s: N = %d, %.0f arrivals, reflected fraction %.4f (%+.2f standard errors), "
      "%d waiting at the end, at most %lld, %d rebases\n",
      scene.c_str(), start.size(), arrivals, b.hits / arrivals, (b.hits / arrivals - p) / se,
      e.waiting(), e.counters.waiting_max, rebases);
  ASSERT_GT(arrivals, 500.0);
  EXPECT_NEAR(b.hits / arrivals, p, 3.0 * se);
  EXPECT_GT(rebases, 0);
  EXPECT_EQ(bad, 0);
  const State<D> end = e.state();
  ASSERT_EQ(end.size(), start.size());
  const long flagged = std::count(end.waiting.begin(), end.waiting.end(), std::uint8_t{1});
  EXPECT_EQ(flagged, e.waiting());
}

TEST(Sieve, ReflectsAtPInThePaperSizeChute2D) {
  paper_size_sieve<2>("paper/disks_poly15.toml",
                      {"run.warmup=0", "run.duration=40", "run.rebase_every=10"});
}
TEST(Sieve, ReflectsAtPInThePaperSizeChute3D16) {
  paper_size_sieve<3>("paper/spheres3d_poly15.toml",
                      {"box.size=[16.0,400.0,16.0]", "grains.count=10800", "run.warmup=0",
                       "run.duration=12", "run.rebase_every=4"});
}
TEST(Sieve, ReflectsAtPInThePaperSizeChute3D32) {
  paper_size_sieve<3>("paper/spheres3d_poly15.toml",
                      {"run.warmup=0", "run.duration=8", "run.rebase_every=4"});
}

}  // namespace
}  // namespace chute
