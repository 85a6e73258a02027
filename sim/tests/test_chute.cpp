// Chute flow on engines built from the small test scenes, D = 2 and 3: exact momentum balance of
// faces and gravity, weight carried, sieve's p, no grain in a wall, long runs without overlap.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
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
  double mass = 0.0;               // M, total grain mass
  double t0 = 0.0, t1 = 0.0;       // measured interval [t0, t1]
  double py0 = 0.0, py1 = 0.0;     // total grain momentum along y at t0 and t1
  double waiting_mass_time = 0.0;  // integral of the waiting line's mass over [t0, t1]
  int waiting_end = 0;             // grains waiting at t1
  double feed = 0.0;              // y-momentum the sieve's drop gave re-entering grains in [t0, t1]
  double v0_max = 0.0;            // largest initial speed
  double seconds = 0.0;           // wall-clock seconds of the whole run
  double measured_seconds = 0.0;  // wall-clock seconds of the measured interval
  long long measured_events = 0;
  std::string error;  // InvariantError message; empty when none
};

template <int D>
ChuteRun<D> run_chute(const std::string& scene, const std::vector<std::string>& sets) {
  ChuteRun<D> r;
  r.scene = parse_scene(test::scene_path(scene), sets);
  r.world = build_world<D>(r.scene);
  const State<D> start = initial_state<D>(r.scene, r.world);
  for (double m : start.mass) r.mass += m;
  for (const Vec<D>& v : start.v) r.v0_max = std::max(r.v0_max, v.norm());
  const auto wall0 = std::chrono::steady_clock::now();
  Engine<D, Mode::gravity> e(r.world, start);
  try {
    e.run_until(r.scene.run.warmup);
    e.tally = {};
    const long long events0 = e.counters.events;
    r.t0 = e.time();
    r.py0 = test::momentum_y<D>(e.state());
    const double w0 = e.waiting_integral(true), feed0 = e.counters.feed_momentum;
    const auto wall1 = std::chrono::steady_clock::now();
    e.run_until(r.scene.run.warmup + r.scene.run.duration);
    r.measured_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall1).count();
    r.t1 = e.time();
    r.py1 = test::momentum_y<D>(e.state());
    r.waiting_mass_time = e.waiting_integral(true) - w0;
    r.waiting_end = e.waiting();
    r.feed = e.counters.feed_momentum - feed0;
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

std::string chute_scene(int d) {
  return d == 2 ? "tests/chute_small_2d.toml" : "tests/chute_small_3d.toml";
}

// The long run of each D (about 3.5 s in Release) and a shorter one with p = 0.5. ctest runs every
// test case in its own process, so each test below makes its run once and checks all it can on it.
template <int D>
ChuteRun<D> long_run() {
  return run_chute<D>(chute_scene(D),
                      D == 2 ? std::vector<std::string>{"run.warmup=100", "run.duration=450"}
                             : std::vector<std::string>{"run.warmup=50", "run.duration=120"});
}

template <int D>
ChuteRun<D> half_sieve_run(bool drift) {
  const std::string d = drift ? "run.drift=true" : "run.drift=false";
  return run_chute<D>(
      chute_scene(D),
      D == 2
          ? std::vector<std::string>{"walls.bottom.p=0.5", "run.warmup=30", "run.duration=100", d}
          : std::vector<std::string>{"walls.bottom.p=0.5", "run.warmup=20", "run.duration=40", d});
}

double face_momentum_y(const std::array<FaceTally, 6>& tally, bool sides_only = false) {
  double p = 0.0;
  for (int f = 0; f < 6; ++f)
    if (!sides_only || f / 2 != 1) p += tally[f].momentum[1];
  return p;
}

// Grains change momentum only by gravity and faces (pair collisions conserve it; the sieve's
// waiting line keeps velocity but for the drop's feed, and gravity acts on the grains in the box
// only): sum of face y-momentum = -(g (M T - int M_waiting dt) + Delta P_y - feed), to round-off.
template <int D>
void momentum_balance(const ChuteRun<D>& r) {
  ASSERT_EQ(r.error, "");
  ASSERT_EQ(r.counters.rests, 0) << "a grain resting on the floor is supported without a tally";
  const double weight = r.scene.g * (r.mass * (r.t1 - r.t0) - r.waiting_mass_time);
  const double faces = face_momentum_y(r.tally);
  const double expected = -(weight + (r.py1 - r.py0) - r.feed);
  std::printf("D = %d, p = %.2f: faces %.10g, -(M g T + dP_y) %.10g, relative difference %.3g\n", D,
              r.scene.walls[1][0].p, faces, expected, std::abs(faces - expected) / weight);
  EXPECT_NEAR(faces, expected, 1e-9 * weight);
}

// Steady flow: walls and sieve carry the weight of the grains in the box and the momentum the
// sieve's drop fed in: sum of face y-momentum / (g int M_in dt + feed) = -1 within 3%.
template <int D>
void weight_carried(const ChuteRun<D>& r) {
  ASSERT_EQ(r.error, "");
  const double weight = r.scene.g * (r.mass * (r.t1 - r.t0) - r.waiting_mass_time) - r.feed;
  const double all = face_momentum_y(r.tally) / weight;
  const double sides = face_momentum_y(r.tally, true) / weight;
  std::printf(
      "D = %d: faces carry %.4f of the weight and feed (feed / weight %.3f), side walls alone "
      "%.4f, sieve %.4f, lid %.4f\n",
      D, -all, -r.feed / (weight + r.feed), -sides, -r.tally[2].momentum[1] / weight,
      -r.tally[3].momentum[1] / weight);
  EXPECT_NEAR(all, -1.0, 0.03);
  EXPECT_LT(sides, -0.1) << "the lossy side walls must carry part of the weight";
  EXPECT_GT(sides, -1.0);
}

// Every bottom arrival reflects with probability p and is otherwise transmitted to the waiting
// line: reflected fraction hits / (hits + transmitted) = p within 3 binomial standard errors; the
// final state holds all N grains, those waiting flagged.
template <int D>
void sieve_fraction(const ChuteRun<D>& r) {
  ASSERT_EQ(r.error, "");
  const double p = r.scene.walls[1][0].p;
  const FaceTally& s = r.tally[2];
  const double draws = static_cast<double>(s.hits + s.transmitted);
  const double se = std::sqrt(p * (1.0 - p) / draws);
  std::printf(
      "D = %d, p = %.2f: %.0f arrivals, reflected fraction %.4f (%+.2f standard errors), "
      "%lld transmitted, %d waiting at the end, at most %lld\n",
      D, p, draws, s.hits / draws, (s.hits / draws - p) / se, s.transmitted, r.waiting_end,
      r.counters.waiting_max);
  ASSERT_GT(draws, 1000.0);
  EXPECT_NEAR(s.hits / draws, p, 3.0 * se);
  ASSERT_EQ(r.final_state.size(), r.scene.grains->count);
  const int flagged = static_cast<int>(
      std::count(r.final_state.waiting.begin(), r.final_state.waiting.end(), std::uint8_t{1}));
  EXPECT_EQ(flagged, r.waiting_end);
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
        if (++outside < 5)
          ADD_FAILURE() << "grain " << i << " axis " << a << " at " << x << ", radius " << rad;
      }
    }
  }
  EXPECT_EQ(outside, 0);
}

// No overlap beyond 1e-9, no InvariantError, the requested end reached; events/s printed. No
// storm of bookkeeping events: besides cube exits, events are mostly collisions; and cube exits
// stay below their kinematic bound. A grain is recentred in its cube (half-width h) at each exit,
// so it exits at most |v| / h times per time unit, and |v| <= v_max = sqrt(v0^2 + 2 g L_y) (the
// sieve, the lid and the walls reflect without gain; collisions dissipate; re-entry keeps v).
// Cubes drifting at the median v_y (|drift| <= v_max) move against a grain at up to 2 v_max, and
// a drifting cube that comes within reach of a y face is placed again, at most once per other
// placement (and once per grain at each rebase): at most 4 N T v_max / h + N (rebases + 1).
template <int D>
void run_clean(const ChuteRun<D>& r) {
  const double t_end = r.scene.run.warmup + r.scene.run.duration;
  const double v_max = std::sqrt(r.v0_max * r.v0_max + 2.0 * r.scene.g * r.world.L[1]);
  const int n = r.scene.grains->count;
  const double exits_bound =
      r.world.drift ? 4.0 * n * t_end * v_max / r.world.h + n * (r.counters.rebases + 1.0)
                    : n * t_end * v_max / r.world.h;
  std::printf(
      "D = %d, p = %.2f: %lld events (%lld collisions, %lld cube exits, bound %.3g) to t = %.6g "
      "in %.2f s, %.3g events/s measured, max overlap %.3g\n",
      D, r.scene.walls[1][0].p, r.counters.events, r.counters.collisions, r.counters.cube_exits,
      exits_bound, r.t1, r.seconds, r.measured_events / r.measured_seconds, r.counters.max_overlap);
  ASSERT_EQ(r.error, "");
  EXPECT_EQ(r.t1, t_end);
  EXPECT_GT(r.counters.collisions, (r.counters.events - r.counters.cube_exits) / 2);
  EXPECT_LT(r.counters.cube_exits, exits_bound);
  EXPECT_LT(r.counters.max_overlap, 1e-9);
}

// The long inelastic run (over 1.5e5 collisions) and the p = 0.5 run, each put through the checks
// above; and the p = 0.5 run with cubes at rest (run.drift = false).
template <int D>
void long_inelastic_run() {
  const ChuteRun<D> r = long_run<D>();
  run_clean<D>(r);
  EXPECT_GT(r.counters.collisions, 150000);
  momentum_balance<D>(r);
  weight_carried<D>(r);
  sieve_fraction<D>(r);
  inside_walls<D>(r);
}

template <int D>
void half_sieve(bool drift = true) {
  const ChuteRun<D> r = half_sieve_run<D>(drift);
  ASSERT_EQ(r.world.drift, drift);
  run_clean<D>(r);
  momentum_balance<D>(r);
  sieve_fraction<D>(r);
  inside_walls<D>(r);
}

TEST(Chute, LongInelasticRun2D) { long_inelastic_run<2>(); }
TEST(Chute, LongInelasticRun3D) { long_inelastic_run<3>(); }
TEST(Chute, SieveHalfOpen2D) { half_sieve<2>(); }
TEST(Chute, SieveHalfOpen3D) { half_sieve<3>(); }
TEST(Chute, SieveHalfOpenCubesAtRest2D) { half_sieve<2>(false); }
TEST(Chute, SieveHalfOpenCubesAtRest3D) { half_sieve<3>(false); }

// A grain resting on a floor is held up by it: over [0, T] the floor takes -(M g T + Delta P_y)
// whether the grain bounces or rests, so a ball dropped from rest and resting at T gives -M g T.
template <int D>
void resting_weight_tallied() {
  World<D> w = test::box_world<D>(Vec<D>::Constant(10.0));
  w.g = 1.0;
  Face& floor = test::face(w, 1, 0);
  floor.law.law = LawKind::constant;
  floor.law.mu_const = 0.5;
  floor.rest_speed = 1e-9;
  test::Grains<D> g;
  g.add(Vec<D>::Constant(5.0), Vec<D>::Zero(), 1.0);
  Engine<D, Mode::gravity> e(w, g.s);
  const double T = 40.0;  // the ball rests from t* = 3 sqrt(8) = 8.49 on
  e.run_until(T);
  ASSERT_EQ(e.counters.rests, 1);
  const State<D> s = e.state();
  ASSERT_EQ(s.v[0][1], 0.0);
  EXPECT_NEAR(face_momentum_y(e.tally), -g.s.mass[0] * w.g * T, 1e-9 * T);
}

TEST(Chute, RestingGrainWeightIsTallied2D) { resting_weight_tallied<2>(); }
TEST(Chute, RestingGrainWeightIsTallied3D) { resting_weight_tallied<3>(); }

}  // namespace
}  // namespace chute
