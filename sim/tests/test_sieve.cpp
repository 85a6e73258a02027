// The sieve's two re-entry rules, D = 2 and 3. The waiting line: a transmitted grain re-enters at
// its own spot below the lid with its velocity (or the drop's speed), or in a lower layer of the
// entry band, waits while no spot is free and enters at the first retry after one clears; grains
// in the box plus grains waiting are N at every rebase; and at the paper's chute sizes the
// reflected fraction of bottom arrivals is p. The capped re-entry: the same entry, but a grain
// whose band is full is reflected elastically at the sieve (a blocked entry) and nothing ever
// waits; at the paper's sizes the sieve's own draws still reflect a fraction p of arrivals, and
// the reflected fraction is p plus the blocked share.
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
World<D> narrow_column(double drop = 0.0, double entry_depth = 0.0,
                       Reentry reentry = Reentry::line) {
  Vec<D> L = Vec<D>::Constant(2.2);
  L[1] = 20.0;
  World<D> w = test::box_world<D>(L);
  w.g = 1.0;
  Face& sieve = test::face(w, 1, 0);
  sieve.kind = WallKind::sieve;
  sieve.p = 0.0;
  sieve.drop = drop;
  sieve.entry_depth = entry_depth;
  sieve.reentry = reentry;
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
void reenters_at_its_spot(double drop, Reentry reentry = Reentry::line) {
  const World<D> w = narrow_column<D>(drop, 0.0, reentry);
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
  EXPECT_EQ(e.counters.entry_blocked, 0);
  EXPECT_EQ(e.tally[2].hits, 0);
}

TEST(Sieve, ReentersAtItsSpotWithItsVelocity2D) { reenters_at_its_spot<2>(0.0); }
TEST(Sieve, ReentersAtItsSpotWithItsVelocity3D) { reenters_at_its_spot<3>(0.0); }
TEST(Sieve, ReentersWithTheDropsSpeed2D) { reenters_at_its_spot<2>(50.0); }
TEST(Sieve, ReentersWithTheDropsSpeed3D) { reenters_at_its_spot<3>(50.0); }
TEST(Sieve, CappedReentersAtAFreeSpotAtOnce2D) { reenters_at_its_spot<2>(0.0, Reentry::capped); }
TEST(Sieve, CappedReentersAtAFreeSpotAtOnce3D) { reenters_at_its_spot<3>(50.0, Reentry::capped); }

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

// Capped re-entry, the only spot taken by A: B is reflected elastically at the sieve at t_b
// (v_y = +|v_hit|, the face takes 2 m |v_hit|), counted as a hit and a blocked entry; nothing
// waits, and B then flies up from y = 1: y = 1 + v dt - dt^2 / 2.
template <int D>
void capped_reflects_a_blocked_entry() {
  const World<D> w = narrow_column<D>(0.0, 0.0, Reentry::capped);
  Engine<D, Mode::gravity> e(w, blocked_spot<D>());
  const double t_b = -1.0 + std::sqrt(1.0 + 2.0 * 1e-3), v_hit = 1.0 + t_b;
  const double t = t_b + 0.1, dt = t - t_b;
  e.run_until(t);
  EXPECT_EQ(e.counters.entry_blocked, 1);
  EXPECT_EQ(e.tally[2].hits, 1);
  EXPECT_EQ(e.tally[2].transmitted, 0);
  EXPECT_EQ(e.counters.reentries, 0);
  EXPECT_EQ(e.waiting(), 0);
  EXPECT_EQ(e.counters.waiting_max, 0);
  EXPECT_NEAR(e.tally[2].momentum[1], -2.0 * v_hit, 1e-12);
  const State<D> s = e.state();
  EXPECT_NEAR(s.v[1][1], v_hit - dt, 1e-12);
  EXPECT_NEAR(s.r[1][1], 1.0 + v_hit * dt - 0.5 * dt * dt, 1e-12);
  EXPECT_EQ(s.r[1][0], 1.1);
}

TEST(Sieve, CappedReflectsABlockedEntry2D) { capped_reflects_a_blocked_entry<2>(); }
TEST(Sieve, CappedReflectsABlockedEntry3D) { capped_reflects_a_blocked_entry<3>(); }

// Capped re-entry with a band of 2a: the lower layer is free, so B enters there at once, as in
// the line (nothing blocked, nothing waiting).
template <int D>
void capped_enters_a_lower_layer() {
  const World<D> w = narrow_column<D>(0.0, 2.0, Reentry::capped);
  Engine<D, Mode::gravity> e(w, blocked_spot<D>());
  const double t_b = -1.0 + std::sqrt(1.0 + 2.0 * 1e-3), t = t_b + 0.01;
  e.run_until(t);
  EXPECT_EQ(e.counters.entry_blocked, 0);
  EXPECT_EQ(e.counters.reentries, 1);
  EXPECT_EQ(e.counters.waiting_max, 0);
  const double dt = t - t_b, v_in = -1.0 - t_b;
  EXPECT_NEAR(e.state().r[1][1], 17.0 + v_in * dt - 0.5 * dt * dt, 1e-9);
}

TEST(Sieve, CappedEntersALowerLayerWhenTheLidsIsTaken2D) { capped_enters_a_lower_layer<2>(); }
TEST(Sieve, CappedEntersALowerLayerWhenTheLidsIsTaken3D) { capped_enters_a_lower_layer<3>(); }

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
  const long long blocked = e.counters.entry_blocked;
  const double drawn = (b.hits - blocked) / arrivals;  // reflected by the sieve's own draws
  std::printf(
      "%s: N = %d, %.0f arrivals, reflected fraction %.4f (%lld blocked), by the draws %.4f "
      "(%+.2f standard errors), %d waiting at the end, at most %lld, %d rebases\n",
      scene.c_str(), start.size(), arrivals, b.hits / arrivals, blocked, drawn, (drawn - p) / se,
      e.waiting(), e.counters.waiting_max, rebases);
  ASSERT_GT(arrivals, 500.0);
  EXPECT_NEAR(drawn, p, 3.0 * se);
  if (w.faces[2].reentry == Reentry::capped) {
    EXPECT_GT(blocked, 0);  // a uniform start fills the lid's layer past what it can take
    EXPECT_EQ(e.counters.waiting_max, 0);
  } else {
    EXPECT_EQ(blocked, 0);
  }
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

TEST(Sieve, CappedReflectsAtPPlusTheBlockedInThePaperSizeChute2D) {
  paper_size_sieve<2>("paper/disks_poly15.toml",
                      {"run.warmup=0", "run.duration=40", "run.rebase_every=10",
                       "walls.bottom.reentry=capped", "walls.bottom.entry_depth=7"});
}
TEST(Sieve, CappedReflectsAtPPlusTheBlockedInThePaperSizeChute3D16) {
  paper_size_sieve<3>(
      "paper/spheres3d_poly15.toml",
      {"box.size=[16.0,400.0,16.0]", "grains.count=10800", "run.warmup=0", "run.duration=12",
       "run.rebase_every=4", "walls.bottom.reentry=capped", "walls.bottom.entry_depth=7"});
}
TEST(Sieve, CappedReflectsAtPPlusTheBlockedInThePaperSizeChute3D32) {
  paper_size_sieve<3>("paper/spheres3d_poly15.toml",
                      {"run.warmup=0", "run.duration=8", "run.rebase_every=4",
                       "walls.bottom.reentry=capped", "walls.bottom.entry_depth=7"});
}

// With p = 0 every reflection at a capped sieve is a blocked entry: hits == blocked, exactly.
template <int D>
void capped_p0_hits_are_blocked(const std::string& scene, std::vector<std::string> sets) {
  sets.insert(sets.end(), {"walls.bottom.p=0", "walls.bottom.reentry=capped"});
  const Scene sc = parse_scene(test::scene_path(scene), sets);
  const World<D> w = build_world<D>(sc);
  Engine<D, Mode::gravity> e(w, initial_state<D>(sc, w));
  e.run_until(sc.run.warmup + sc.run.duration);
  EXPECT_GT(e.tally[2].hits, 0);
  EXPECT_EQ(e.tally[2].hits, e.counters.entry_blocked);
  EXPECT_GT(e.tally[2].transmitted, 0);
}

TEST(Sieve, CappedAtP0EveryReflectionIsBlocked2D) {
  capped_p0_hits_are_blocked<2>("paper/disks_poly15.toml", {"run.warmup=0", "run.duration=10"});
}
TEST(Sieve, CappedAtP0EveryReflectionIsBlocked3D) {
  capped_p0_hits_are_blocked<3>(
      "paper/spheres3d_poly15.toml",
      {"box.size=[8.0,400.0,8.0]", "grains.count=2700", "run.warmup=0", "run.duration=10"});
}

}  // namespace
}  // namespace chute
