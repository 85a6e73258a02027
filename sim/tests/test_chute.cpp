// Chute flow physics on engines built from the small test scenes, in D = 2 and D = 3: the exact
// momentum balance of faces and gravity, the weight carried, the sieve's p, no grain in a wall.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "helpers.hpp"

namespace chute {
namespace {

// One chute run: warm-up, then a measured interval with the face tally reset at its start.
template <int D>
struct ChuteRun {
  Scene scene;
  World<D> world;
  State<D> final_state;
  std::array<FaceTally, 6> tally{};
  Counters counters;
  double mass = 0.0;                 // M, total grain mass
  double t0 = 0.0, t1 = 0.0;         // measured interval [t0, t1]
  double py0 = 0.0, py1 = 0.0;       // total grain momentum along y at t0 and t1
  double seconds = 0.0;              // wall-clock seconds of the whole run
  long long measured_events = 0;
  std::string error;                 // InvariantError message; empty when none
};

template <int D>
double momentum_y(const State<D>& s) {
  double p = 0.0;
  for (int i = 0; i < s.size(); ++i) p += s.mass[i] * s.v[i][1];
  return p;
}

template <int D>
ChuteRun<D> run_chute(const std::string& scene, const std::vector<std::string>& sets) {
  ChuteRun<D> r;
  r.scene = parse_scene(test::scene_path(scene), sets);
  r.world = build_world<D>(r.scene);
  const State<D> start = initial_state<D>(r.scene, r.world);
  for (double m : start.mass) r.mass += m;
  const auto wall0 = std::chrono::steady_clock::now();
  Engine<D, Mode::gravity> e(r.world, start);
  try {
    e.run_until(r.scene.run.warmup);
    e.tally = {};
    const long long events0 = e.counters.events;
    r.t0 = e.time();
    r.py0 = momentum_y<D>(e.state());
    e.run_until(r.scene.run.warmup + r.scene.run.duration);
    r.t1 = e.time();
    r.py1 = momentum_y<D>(e.state());
    r.measured_events = e.counters.events - events0;
  } catch (const InvariantError& x) {
    r.error = x.what();
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  r.tally = e.tally;
  r.counters = e.counters;
  r.final_state = e.state();
  return r;
}

std::string chute_scene(int d) { return d == 2 ? "tests/chute_small_2d.toml" : "tests/chute_small_3d.toml"; }

// The long runs (about 4 s each in Release) serve every check below; each is made once.
template <int D>
const ChuteRun<D>& long_run() {
  static const ChuteRun<D> r = run_chute<D>(
      chute_scene(D), D == 2 ? std::vector<std::string>{"run.warmup=100", "run.duration=450"}
                             : std::vector<std::string>{"run.warmup=50", "run.duration=120"});
  return r;
}

template <int D>
const ChuteRun<D>& half_sieve_run() {
  static const ChuteRun<D> r = run_chute<D>(
      chute_scene(D), D == 2 ? std::vector<std::string>{"walls.bottom.p=0.5", "run.warmup=30", "run.duration=100"}
                             : std::vector<std::string>{"walls.bottom.p=0.5", "run.warmup=20", "run.duration=40"});
  return r;
}

double face_momentum_y(const std::array<FaceTally, 6>& tally, bool sides_only = false) {
  double p = 0.0;
  for (int f = 0; f < 6; ++f)
    if (!sides_only || f / 2 != 1) p += tally[f].momentum[1];
  return p;
}

// Grains change momentum only by gravity and faces (pair collisions conserve it; the sieve's
// re-entry keeps velocity): sum of face y-momentum = -(M g T + Delta P_y), to round-off.
template <int D>
void momentum_balance() {
  const ChuteRun<D>& r = long_run<D>();
  ASSERT_EQ(r.error, "");
  ASSERT_EQ(r.counters.rests, 0) << "a grain resting on the floor is supported without a tally";
  const double weight = r.mass * r.scene.g * (r.t1 - r.t0);
  const double faces = face_momentum_y(r.tally);
  const double expected = -(weight + (r.py1 - r.py0));
  std::printf("D = %d: faces %.10g, -(M g T + dP_y) %.10g, relative difference %.3g\n", D, faces,
              expected, std::abs(faces - expected) / weight);
  EXPECT_NEAR(faces, expected, 1e-9 * weight);
}

TEST(Chute, MomentumBalanceIsExact2D) { momentum_balance<2>(); }
TEST(Chute, MomentumBalanceIsExact3D) { momentum_balance<3>(); }

// Steady flow: walls and sieve carry the weight, sum of face y-momentum / (M g T) = -1 within 3%.
template <int D>
void weight_carried() {
  const ChuteRun<D>& r = long_run<D>();
  ASSERT_EQ(r.error, "");
  const double weight = r.mass * r.scene.g * (r.t1 - r.t0);
  const double all = face_momentum_y(r.tally) / weight;
  const double sides = face_momentum_y(r.tally, true) / weight;
  std::printf("D = %d: faces carry %.4f of the weight, side walls alone %.4f, sieve %.4f, lid %.4f\n",
              D, -all, -sides, -r.tally[2].momentum[1] / weight, -r.tally[3].momentum[1] / weight);
  EXPECT_NEAR(all, -1.0, 0.03);
  EXPECT_LT(sides, -0.1) << "the lossy side walls must carry part of the weight";
  EXPECT_GT(sides, -1.0);
}

TEST(Chute, WallsAndSieveCarryTheWeight2D) { weight_carried<2>(); }
TEST(Chute, WallsAndSieveCarryTheWeight3D) { weight_carried<3>(); }

// Every bottom draw reflects with probability p: hits count the reflected and the blocked (drawn to
// pass but no room at the top), so reflected / draws = (hits - blocked) / (hits + transmitted).
template <int D>
void sieve_fraction(const ChuteRun<D>& r) {
  ASSERT_EQ(r.error, "");
  const double p = r.scene.walls[1][0].p;
  const FaceTally& s = r.tally[2];
  const double draws = static_cast<double>(s.hits + s.transmitted);
  const double reflected = static_cast<double>(s.hits - s.blocked);
  const double se = std::sqrt(p * (1.0 - p) / draws);
  std::printf("D = %d, p = %.2f: %.0f draws, reflected fraction %.4f (%+.2f standard errors), "
              "%lld transmitted, %lld blocked\n",
              D, p, draws, reflected / draws, (reflected / draws - p) / se, s.transmitted, s.blocked);
  ASSERT_GT(draws, 2000.0);
  EXPECT_NEAR(reflected / draws, p, 4.0 * se);
}

TEST(Chute, SieveReflectsFractionP2D) {
  sieve_fraction<2>(long_run<2>());
  sieve_fraction<2>(half_sieve_run<2>());
}
TEST(Chute, SieveReflectsFractionP3D) {
  sieve_fraction<3>(long_run<3>());
  sieve_fraction<3>(half_sieve_run<3>());
}

// Final positions: r - 1e-9 <= x_a <= L_a - r + 1e-9 on every non-periodic axis.
template <int D>
void inside_walls(const ChuteRun<D>& r) {
  ASSERT_EQ(r.error, "");
  const State<D>& s = r.final_state;
  ASSERT_EQ(s.size(), r.scene.grains->count);
  int outside = 0;
  for (int a = 0; a < D; ++a) {
    if (axis_periodic(r.scene, a)) continue;
    for (int i = 0; i < s.size(); ++i) {
      const double x = s.r[i][a], rad = s.radius[i];
      if (x < rad - 1e-9 || x > r.world.L[a] - rad + 1e-9) {
        if (++outside < 5) ADD_FAILURE() << "grain " << i << " axis " << a << " at " << x << ", radius " << rad;
      }
    }
  }
  EXPECT_EQ(outside, 0);
}

TEST(Chute, NoGrainInsideAWall2D) {
  inside_walls<2>(long_run<2>());
  inside_walls<2>(half_sieve_run<2>());
}
TEST(Chute, NoGrainInsideAWall3D) {
  inside_walls<3>(long_run<3>());
  inside_walls<3>(half_sieve_run<3>());
}

// The long inelastic run: no overlap beyond 1e-9, no InvariantError, the requested end reached.
template <int D>
void long_run_clean() {
  const ChuteRun<D>& r = long_run<D>();
  const double t_end = r.scene.run.warmup + r.scene.run.duration;
  std::printf("D = %d: %lld events (%lld collisions) to t = %.6g in %.2f s, %.3g events/s "
              "measured, max overlap %.3g\n",
              D, r.counters.events, r.counters.collisions, r.t1, r.seconds,
              r.measured_events / r.seconds, r.counters.max_overlap);
  ASSERT_EQ(r.error, "");
  EXPECT_EQ(r.t1, t_end);
  EXPECT_GT(r.counters.events, 1000000);
  EXPECT_GT(r.counters.collisions, r.counters.events / 4);
  EXPECT_LT(r.counters.max_overlap, 1e-9);
}

TEST(Chute, LongInelasticRunStaysClean2D) { long_run_clean<2>(); }
TEST(Chute, LongInelasticRunStaysClean3D) { long_run_clean<3>(); }

}  // namespace
}  // namespace chute
