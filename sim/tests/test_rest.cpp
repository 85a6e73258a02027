// The rest rule of grains on grains (core/engine_rest.hpp), D = 2 and 3, on the small test chutes
// closed at the bottom (sieve p = 1): the pile settles and the run completes; every grain sleeps
// (kinetic energy 0, below the bound N m_max v_s^2 / 2), no two overlap, a settled pile makes no
// events at all, and the faces took P(0) - P(T) - M g T along y (the whole weight). A grain
// dropped onto the settled pile wakes grains near where it lands only, and the pile settles again.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "helpers.hpp"

namespace chute {
namespace {

constexpr std::uint8_t kAsleep = 3;  // Engine's resting_ code of a sleeper

template <int D>
const char* chute_scene() {
  return D == 2 ? "tests/chute_small_2d.toml" : "tests/chute_small_3d.toml";
}

template <int D>
double faces_y(const Engine<D, Mode::gravity>& e) {
  double p = 0.0;
  for (const FaceTally& t : e.tally) p += t.momentum[1];
  return p;
}

// Smallest surface gap over all pairs (minimum image on periodic axes).
template <int D>
double min_gap(const State<D>& s, const World<D>& w) {
  double gap = 1e300;
  for (int i = 0; i < s.size(); ++i)
    for (int j = i + 1; j < s.size(); ++j) {
      Vec<D> d = s.r[j] - s.r[i];
      for (int a = 0; a < D; ++a) d[a] -= w.L[a] * std::nearbyint(d[a] * w.inv_period[a]);
      gap = std::min(gap, d.norm() - s.radius[i] - s.radius[j]);
    }
  return gap;
}

template <int D>
EngineImage<D> image_now(Engine<D, Mode::gravity>& e) {
  EngineImage<D> im;
  e.on_rebase([&] { im = e.image(); });
  e.rebase_now();
  e.on_rebase(nullptr);
  return im;
}

template <int D>
void closed_chute_settles() {
  const Scene sc = parse_scene(test::scene_path(chute_scene<D>()), {"walls.bottom.p=1.0"});
  const World<D> w = build_world<D>(sc);
  const State<D> start = initial_state<D>(sc, w);
  const int n = start.size();
  double M = 0.0, m_max = 0.0;
  for (double m : start.mass) M += m, m_max = std::max(m_max, m);
  Engine<D, Mode::gravity> e(w, start);
  const double T = 200.0;
  e.run_until(T);
  const State<D> end = e.state();
  const EngineImage<D> im = image_now(e);
  const long asleep = std::count(im.resting.begin(), im.resting.end(), kAsleep);
  const double ke = 0.5 * [&] {
    double s = 0.0;
    for (int i = 0; i < n; ++i) s += end.mass[i] * end.v[i].squaredNorm();
    return s;
  }();
  const double bound = 0.5 * n * m_max * w.sleep_speed * w.sleep_speed;
  const double balance =
      faces_y(e) - (test::momentum_y(start) - test::momentum_y(end) - M * w.g * T);
  std::printf(
      "D = %d: %d grains, %lld events in %.0f time units, %ld asleep, kinetic energy %.3g "
      "(bound %.3g), %lld sleeps, %lld wakes, weight balance off by %.3g of M g T\n",
      D, n, e.counters.events, T, asleep, ke, bound, e.counters.sleeps, e.counters.wakes,
      balance / (M * w.g * T));
  EXPECT_EQ(asleep, n);
  EXPECT_LE(ke, bound);
  EXPECT_GT(min_gap(end, w), -w.overlap_tolerance);
  EXPECT_NEAR(balance, 0.0, 1e-9 * M * w.g * T);
  // Settled: another 100 time units cost no event, and the bottom face takes exactly M g dt.
  const long long events = e.counters.events;
  const double bottom = e.tally[2].momentum[1];
  e.run_until(T + 100.0);
  EXPECT_EQ(e.counters.events, events);
  EXPECT_NEAR(e.tally[2].momentum[1] - bottom, -M * w.g * 100.0, 1e-9 * M * w.g * 100.0);
}

TEST(Rest, ClosedChuteSettlesAndCompletes2D) { closed_chute_settles<2>(); }
TEST(Rest, ClosedChuteSettlesAndCompletes3D) { closed_chute_settles<3>(); }

// Settle a wide closed chute (80a in 2D, 32a x 32a in 3D) for 300 time units (a few grains may
// still slide on the frictionless floor), then drop one grain (radius 1) from 1a above the top of
// the pile at mid-width: it lands at about sqrt(2 g) = 1.4 sqrt(g a), above wake_speed, and wakes
// grains near where it lands: fewer than a fifth of the sleepers move at all (measured: 91 of
// 1,200 in 2D, the farthest 23a away; 155 of 4,000 in 3D, the farthest 14a away), and after 100
// time units the sleepers are as many as before plus the dropped grain.
template <int D>
void dropped_grain_wakes_locally() {
  const Scene sc = parse_scene(
      test::scene_path(chute_scene<D>()),
      {"walls.bottom.p=1.0", D == 2 ? "box.size=[80.0,80.0]" : "box.size=[32.0,60.0,32.0]",
       D == 2 ? "grains.count=1200" : "grains.count=4000"});
  const World<D> w = build_world<D>(sc);
  Engine<D, Mode::gravity> settle(w, initial_state<D>(sc, w));
  settle.run_until(300.0);
  EngineImage<D> im = image_now(settle);
  const int n = im.size();
  const long asleep = std::count(im.resting.begin(), im.resting.end(), kAsleep);
  ASSERT_GE(asleep, n - 4);  // a few may still slide to and fro on the frictionless floor
  Vec<D> drop = w.L / 2.0;
  drop[1] = 0.0;
  for (int i = 0; i < n; ++i) drop[1] = std::max(drop[1], im.r[i][1] + im.R[i]);
  drop[1] += 1.0;
  im.r.push_back(drop);
  im.v.push_back(Vec<D>::Zero());
  im.R.push_back(1.0);
  im.mass.push_back(1.0);
  for (ImageColumn& c : im.columns) c.values.push_back(c.initial);
  im.id.push_back(n);
  im.count.push_back(0);
  im.resting.push_back(0);
  std::vector<Vec<D>> before(n);
  std::vector<bool> slept(n);
  for (int i = 0; i < n; ++i)
    before[im.id[i]] = im.r[i], slept[im.id[i]] = im.resting[i] == kAsleep;
  Engine<D, Mode::gravity> e(w, im);
  e.run_until(e.time() + 100.0);
  const State<D> s = e.state();
  const EngineImage<D> after = image_now(e);
  Vec<D> land = s.r[n];
  int moved = 0;
  double farthest = 0.0;
  for (int i = 0; i < n; ++i) {
    if (!slept[i]) continue;
    if ((s.r[i] - before[i]).norm() <= 1e-12) continue;
    ++moved;
    Vec<D> d = s.r[i] - land;
    for (int a = 0; a < D; ++a) d[a] -= w.L[a] * std::nearbyint(d[a] * w.inv_period[a]);
    farthest = std::max(farthest, d.norm());
  }
  std::printf(
      "D = %d: the dropped grain woke %lld, moved %d of %d grains, the farthest %.2fa "
      "from it\n",
      D, e.counters.wakes - settle.counters.wakes, moved, n, farthest);
  EXPECT_GT(e.counters.wakes, settle.counters.wakes);
  EXPECT_GT(moved, 0);
  EXPECT_LT(moved, n / 5);
  EXPECT_GE(std::count(after.resting.begin(), after.resting.end(), kAsleep), asleep + 1);
  EXPECT_GT(min_gap(s, w), -w.overlap_tolerance);
}

TEST(Rest, DroppedGrainWakesThePileLocally2D) { dropped_grain_wakes_locally<2>(); }
TEST(Rest, DroppedGrainWakesThePileLocally3D) { dropped_grain_wakes_locally<3>(); }

}  // namespace
}  // namespace chute
