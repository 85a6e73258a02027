// Tests for the event predictors in core/predict.hpp (pairs, faces, cube exits, one-resting pairs)
// in D = 2 and 3: closed forms in long double and brute-force time stepping plus bisection.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <type_traits>
#include <utility>

#include "core/predict.hpp"

using namespace chute;

namespace {

using ld = long double;

double rel_err(double got, ld want) {
  return static_cast<double>(std::fabs((static_cast<ld>(got) - want) / want));
}

// First t in (0, T] with f(t) <= 0 (f(0) > 0): scan n steps, then bisect to round-off.
double first_crossing(const std::function<double(double)>& f, double T, int n) {
  double lo = 0.0;
  for (int k = 1; k <= n; ++k) {
    const double hi = T * k / n;
    if (f(hi) <= 0.0) {
      double a = lo, b = hi;
      for (int it = 0; it < 200 && b - a > 0.0; ++it) {
        const double m = 0.5 * (a + b);
        if (m <= a || m >= b) break;
        (f(m) <= 0.0 ? b : a) = m;
      }
      return b;
    }
    lo = hi;
  }
  return kNever;
}

// Smaller root of |dr + dv t|^2 = S^2 in long double (NaN when they miss).
template <int D>
ld linear_contact_ld(const Vec<D>& dr, const Vec<D>& dv, double S) {
  ld A = 0, B = 0, C = -static_cast<ld>(S) * S;
  for (int a = 0; a < D; ++a) {
    A += static_cast<ld>(dv[a]) * dv[a];
    B += 2.0L * dr[a] * dv[a];
    C += static_cast<ld>(dr[a]) * dr[a];
  }
  const ld disc = B * B - 4 * A * C;
  if (disc < 0) return std::nanl("");
  return 2 * C / (-B + std::sqrt(disc));
}

template <int D>
Vec<D> vec(double x, double y, double z = 0.0) {
  Vec<D> v;
  v[0] = x;
  v[1] = y;
  if constexpr (D == 3) v[2] = z;
  return v;
}

template <class T>
class PredictDim : public ::testing::Test {};
using Dims = ::testing::Types<std::integral_constant<int, 2>, std::integral_constant<int, 3>>;
TYPED_TEST_SUITE(PredictDim, Dims);

}  // namespace

TYPED_TEST(PredictDim, PairHeadOnMeetsAtGapOverSpeed) {
  constexpr int D = TypeParam::value;
  for (double u : {1e-3, 0.7, 50.0}) {
    const Vec<D> dr = vec<D>(3.0, 0.0), dv = vec<D>(-u, 0.0);
    EXPECT_LT(rel_err(pair_time<D>(dr, dv, 1.0, 1.0, 0.0), (3.0L - 1.0L) / u), 1e-15) << u;
  }
  // Along the diagonal of all axes.
  const Vec<D> n = Vec<D>::Ones().normalized();
  EXPECT_LT(rel_err(pair_time<D>(n * 2.5, -n * 0.5, 1.0, 1.0, 0.0), 1.5L / 0.5L), 1e-14);
}

TYPED_TEST(PredictDim, PairObliqueMatchesImpactParameterFormula) {
  // dr = (X, b) with dv = (-u, 0): contact at (X - sqrt(S^2 - b^2)) / u.
  constexpr int D = TypeParam::value;
  const double X = 4.0, b = 0.6, u = 2.0, S = 1.1;
  const Vec<D> dr = D == 3 ? vec<D>(X, b * 0.6, b * 0.8) : vec<D>(X, b);
  const Vec<D> dv = vec<D>(-u, 0.0);
  const ld want = (X - std::sqrt(static_cast<ld>(S) * S - static_cast<ld>(b) * b)) / u;
  EXPECT_LT(rel_err(pair_time<D>(dr, dv, S, 1.0, 0.0), want), 1e-14);
}

TYPED_TEST(PredictDim, PairRandomApproachesMatchLongDoubleAndTouch) {
  constexpr int D = TypeParam::value;
  std::mt19937_64 gen(7 + D);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  int hits = 0, misses = 0;
  for (int k = 0; k < 40000; ++k) {
    Vec<D> dr, dv;
    for (int a = 0; a < D; ++a) dr[a] = 3.0 * U(gen), dv[a] = U(gen);
    const double S = 1.0 + 0.5 * U(gen);
    if (dr.norm() <= S * 1.001) continue;
    const double t = pair_time<D>(dr, dv, S, 1.0, 0.0);
    const ld want = linear_contact_ld<D>(dr, dv, S);
    if (dr.dot(dv) >= 0.0 || std::isnan(want)) {
      EXPECT_EQ(t, kNever);
      ++misses;
      continue;
    }
    // Skip near-grazing pairs, where the time is ill-conditioned.
    const ld Ald = static_cast<ld>(dv.squaredNorm()), Bld = 2.0L * dr.dot(dv);
    const ld Cld = static_cast<ld>(dr.squaredNorm()) - static_cast<ld>(S) * S;
    if (Bld * Bld - 4 * Ald * Cld < 1e-3L * Bld * Bld) continue;
    ASSERT_LT(rel_err(t, want), 1e-12) << k;
    EXPECT_NEAR((dr + dv * t).norm(), S, 1e-12);
    ++hits;
  }
  EXPECT_GT(hits, 1000);
  EXPECT_GT(misses, 1000);
}

TYPED_TEST(PredictDim, PairMissAndRecedingNever) {
  constexpr int D = TypeParam::value;
  EXPECT_EQ(pair_time<D>(vec<D>(4.0, 1.2), vec<D>(-1.0, 0.0), 1.0, 1.0, 0.0), kNever);  // b > S
  EXPECT_EQ(pair_time<D>(vec<D>(4.0, 0.0), vec<D>(1.0, 0.0), 1.0, 1.0, 0.0), kNever);   // away
  EXPECT_EQ(pair_time<D>(vec<D>(4.0, 0.0), vec<D>(0.0, 1.0), 1.0, 1.0, 0.0), kNever);   // dr.dv = 0
  EXPECT_EQ(pair_time<D>(vec<D>(4.0, 0.0), Vec<D>::Zero(), 1.0, 1.0, 0.0), kNever);
}

TYPED_TEST(PredictDim, PairOverlapRoundOffRules) {
  constexpr int D = TypeParam::value;
  const Vec<D> dr = vec<D>(1.0 - 1e-13, 0.0);
  EXPECT_EQ(pair_time<D>(dr, vec<D>(-1.0, 0.3), 1.0, 1.0, 0.0), 0.0);    // approaching: now
  EXPECT_EQ(pair_time<D>(dr, vec<D>(1.0, 0.3), 1.0, 1.0, 0.0), kNever);  // receding: never
  EXPECT_EQ(pair_time<D>(dr, vec<D>(-1.0, 0.3), 1.0, 1.0, 0.05), 0.0);   // growth, approaching
}

TYPED_TEST(PredictDim, PairGrowthMatchesBruteForce) {
  // s(t) = S (s0 + gamma t): the first zero of |dr + dv t| - s(t) found on a 2e5-point grid.
  constexpr int D = TypeParam::value;
  struct Case {
    Vec<D> dr, dv;
    double S, s0, gamma;
  };
  const Case cases[] = {
      {vec<D>(3.0, 0.5, 0.2), vec<D>(-1.0, 0.1, 0.05), 1.0, 1.0, 0.05},   // approaching
      {vec<D>(2.0, 0.0, 0.3), vec<D>(0.05, 0.02, 0.0), 1.0, 1.0, 0.1},    // receding, caught up
      {vec<D>(1.5, -0.7, 0.4), vec<D>(0.3, -0.2, 0.1), 0.8, 0.9, 0.5},    // receding, fast growth
      {vec<D>(-2.0, 1.0, -0.5), vec<D>(0.8, -0.9, 0.2), 1.2, 0.7, 0.02},  // oblique approach
      {vec<D>(2.2, 0.0, 0.0), vec<D>(0.0, 0.1, 0.0), 1.0, 1.0, 0.2},      // passing sideways
  };
  for (const Case& c : cases) {
    const double t = pair_time<D>(c.dr, c.dv, c.S, c.s0, c.gamma);
    const auto f = [&](double s) { return (c.dr + c.dv * s).norm() - c.S * (c.s0 + c.gamma * s); };
    const double want = first_crossing(f, 60.0, 200000);
    ASSERT_LT(want, kNever) << "case " << &c - cases;
    EXPECT_LT(rel_err(t, want), 1e-9) << "t=" << t << " brute=" << want;
    EXPECT_NEAR(f(t), 0.0, 1e-12);
  }
  // At rest: the radii reach |dr| at (|dr| / S - s0) / gamma.
  const Vec<D> dr = vec<D>(1.7, 0.9, 0.0);
  const double t = pair_time<D>(dr, Vec<D>::Zero(), 1.0, 1.0, 0.01);
  EXPECT_LT(rel_err(t, (std::sqrt(1.7L * 1.7L + 0.9L * 0.9L) - 1.0L) / 0.01L), 1e-12);
}

TYPED_TEST(PredictDim, PairGrowthOutrunNever) {
  // Receding at speed 1 while the sum of radii grows at 0.1: never.
  constexpr int D = TypeParam::value;
  const Vec<D> dr = vec<D>(2.0, 0.0), dv = vec<D>(1.0, 0.0);
  EXPECT_EQ(pair_time<D>(dr, dv, 1.0, 1.0, 0.1), kNever);
  const auto f = [&](double s) { return (dr + dv * s).norm() - (1.0 + 0.1 * s); };
  EXPECT_EQ(first_crossing(f, 1000.0, 10000), kNever);
}

TEST(PredictFace, FloorDropFromRest) {
  // y0 - r = H, v = 0, acc = -g: lands at sqrt(2 H / g).
  for (double g : {1.0, 9.81}) {
    for (double y0 : {0.6, 2.0, 17.5}) {
      const double r = 0.5;
      const Exit e = face_time(0, y0, 0.0, -g, 20.0, r, 0.0);
      EXPECT_FALSE(e.apex);
      EXPECT_LT(rel_err(e.t, std::sqrt(2.0L * (static_cast<ld>(y0) - r) / g)), 1e-15);
    }
  }
}

TEST(PredictFace, FloorThrowUpLandsAtLaterRoot) {
  // v > 0 up from height H above the floor: (v + sqrt(v^2 + 2 g H)) / g.
  const double g = 9.81, r = 0.5, y0 = 1.5, v = 3.0, H = y0 - r;
  const ld want = (v + std::sqrt(static_cast<ld>(v) * v + 2.0L * g * H)) / g;
  EXPECT_LT(rel_err(face_time(0, y0, v, -g, 100.0, r, 0.0).t, want), 1e-15);
}

TEST(PredictFace, LidReachedOnlyByFastThrows) {
  // Lid at L: gap H = L - y0 - r; reached first at (v - sqrt(v^2 - 2 g H)) / g if v^2 > 2 g H.
  const double g = 9.81, L = 10.0, r = 0.5, y0 = 8.0, H = L - y0 - r;
  const double vc = std::sqrt(2.0 * g * H);
  for (double v : {1.01 * vc, 2.0 * vc, 100.0}) {
    const ld want = (v - std::sqrt(static_cast<ld>(v) * v - 2.0L * g * H)) / g;
    const Exit e = face_time(1, y0, v, -g, L, r, 0.0);
    EXPECT_FALSE(e.apex);
    EXPECT_LT(rel_err(e.t, want), 1e-13) << v;
  }
  EXPECT_EQ(face_time(1, y0, 0.99 * vc, -g, L, r, 0.0).t, kNever);
  EXPECT_EQ(face_time(1, y0, -1.0, -g, L, r, 0.0).t, kNever);
  // Without gravity: H / v.
  EXPECT_LT(rel_err(face_time(1, y0, 0.25, 0.0, L, r, 0.0).t, H / 0.25L), 1e-15);
}

TEST(PredictFace, GrowingRadiusMeetsFace) {
  // No gravity, radius rho + rho_dot t: floor gap (x - rho) / (rho_dot - v), lid likewise.
  EXPECT_LT(rel_err(face_time(0, 2.0, -0.1, 0.0, 10.0, 0.5, 0.2).t, 1.5L / 0.3L), 1e-15);
  EXPECT_LT(rel_err(face_time(1, 8.0, 0.1, 0.0, 10.0, 0.5, 0.2).t, 1.5L / 0.3L), 1e-15);
  EXPECT_EQ(face_time(0, 2.0, 0.3, 0.0, 10.0, 0.5, 0.2).t, kNever);  // outruns its growth
}

TEST(PredictFace, RoundOffInsideFloorApexOrLaterCrossing) {
  // Centre d below r: slower than sqrt(2 g d) up -> apex at v / g; faster -> lands again.
  const double g = 9.81, r = 0.5, d = 1e-11, vc = std::sqrt(2.0 * g * d);
  const Exit slow = face_time(0, r - d, 0.5 * vc, -g, 10.0, r, 0.0);
  EXPECT_TRUE(slow.apex);
  EXPECT_LT(rel_err(slow.t, 0.5L * vc / g), 1e-12);
  const double v = 0.01;
  const Exit fast = face_time(0, r - d, v, -g, 10.0, r, 0.0);
  EXPECT_FALSE(fast.apex);
  const ld x0 = static_cast<ld>(r - d) - r;  // the gap as the function sees it
  EXPECT_LT(rel_err(fast.t, (v + std::sqrt(static_cast<ld>(v) * v + 2.0L * g * x0)) / g), 1e-12);
  EXPECT_EQ(face_time(0, r - d, -0.1, -g, 10.0, r, 0.0).t, 0.0);  // moving further in: now
  // Inside the lid by d: moving up leaves now; moving down, gravity only takes it further away.
  EXPECT_EQ(face_time(1, 10.0 - r + d, 0.1, -g, 10.0, r, 0.0).t, 0.0);
  EXPECT_EQ(face_time(1, 10.0 - r + d, -1e-9, -g, 10.0, r, 0.0).t, kNever);
}

TEST(PredictCube, ThrowTurningInsideLeavesThroughBottom) {
  // From the centre, v up with v^2 < 2 g h: exits at the bottom, (v + sqrt(v^2 + 2 g h)) / g.
  const double g = 9.81, h = 0.4, c = 3.0, v = 0.9 * std::sqrt(2.0 * g * h);
  const ld want = (v + std::sqrt(static_cast<ld>(v) * v + 2.0L * g * h)) / g;
  EXPECT_LT(rel_err(cube_exit_time(c, v, -g, c, h), want), 1e-15);
}

TEST(PredictCube, FastThrowLeavesThroughTop) {
  // v^2 > 2 g h: exits at the top, (v - sqrt(v^2 - 2 g h)) / g.
  const double g = 9.81, h = 0.4, c = 3.0, v = 1.1 * std::sqrt(2.0 * g * h);
  const ld want = (v - std::sqrt(static_cast<ld>(v) * v - 2.0L * g * h)) / g;
  EXPECT_LT(rel_err(cube_exit_time(c, v, -g, c, h), want), 1e-13);
  // Straight line without gravity: (c + h - x) / v.
  EXPECT_LT(rel_err(cube_exit_time(c + 0.1, 2.0, 0.0, c, h), 0.3L / 2.0L), 1e-15);
  EXPECT_LT(rel_err(cube_exit_time(c + 0.1, -2.0, 0.0, c, h), 0.5L / 2.0L), 1e-15);
  EXPECT_EQ(cube_exit_time(c + 0.1, 0.0, 0.0, c, h), kNever);
}

TEST(PredictCube, ApexAtTheTopFace) {
  // v^2 = 2 g h exactly (g = 2, h = 1, v = 2): touches the top at the apex t = v / g = 1.
  EXPECT_DOUBLE_EQ(cube_exit_time(0.0, 2.0, -2.0, 0.0, 1.0), 1.0);
  // Just short of it: no phantom top crossing, exits at the bottom (1 + sqrt(1 + 1)) = 2.414.
  const double v = 2.0 * (1.0 - 1e-9);
  const ld want = (v + std::sqrt(static_cast<ld>(v) * v + 4.0L)) / 2.0L;
  EXPECT_LT(rel_err(cube_exit_time(0.0, v, -2.0, 0.0, 1.0), want), 1e-14);
  // Just past it: crosses the top before the apex.
  const double w = 2.0 * (1.0 + 1e-9);
  const ld want_w = (w - std::sqrt(static_cast<ld>(w) * w - 4.0L)) / 2.0L;
  EXPECT_LT(rel_err(cube_exit_time(0.0, w, -2.0, 0.0, 1.0), want_w), 1e-10);
  EXPECT_LT(cube_exit_time(0.0, w, -2.0, 0.0, 1.0), 1.0);
}

TEST(PredictCube, RoundOffBelowBottomFaceExitsAtApex) {
  // Centre d below c - h, rising slower than sqrt(2 g d): leaves (for good) at its apex v / g.
  const double g = 9.81, h = 0.4, c = 3.0, d = 1e-12, vc = std::sqrt(2.0 * g * d);
  const double x = c - h - d;
  EXPECT_LT(rel_err(cube_exit_time(x, 0.5 * vc, -g, c, h), 0.5L * vc / g), 1e-12);
  EXPECT_EQ(cube_exit_time(x, -0.1, -g, c, h), 0.0);
}

TYPED_TEST(PredictDim, CubeAndFaceExitsMatchBruteForceFlight) {
  // Random flights in a box of side 6 under gravity along -y: the first cube exit (min over axes)
  // and the first face contact (min over 2 D faces) against stepping of the parabola.
  constexpr int D = TypeParam::value;
  std::mt19937_64 gen(99 + D);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const double g = 2.0, h = 0.4, L = 6.0, rho = 0.5;
  for (int k = 0; k < 200; ++k) {
    Vec<D> c, x, v;
    for (int a = 0; a < D; ++a) {
      c[a] = 3.0 + U(gen);
      x[a] = c[a] + 0.9 * h * U(gen);
      v[a] = 2.0 * U(gen);
    }
    const auto pos = [&](int a, double t) {
      return x[a] + v[a] * t - (a == 1 ? 0.5 * g * t * t : 0.0);
    };
    double cube = kNever, face = kNever;
    for (int a = 0; a < D; ++a) {
      const double acc = a == 1 ? -g : 0.0;
      cube = std::min(cube, cube_exit_time(x[a], v[a], acc, c[a], h));
      face = std::min(face, face_time(0, x[a], v[a], acc, L, rho, 0.0).t);
      face = std::min(face, face_time(1, x[a], v[a], acc, L, rho, 0.0).t);
    }
    const auto in_cube = [&](double t) {
      double m = kNever;
      for (int a = 0; a < D; ++a) m = std::min(m, h - std::fabs(pos(a, t) - c[a]));
      return m;
    };
    const auto in_box = [&](double t) {
      double m = kNever;
      for (int a = 0; a < D; ++a) m = std::min({m, pos(a, t) - rho, L - rho - pos(a, t)});
      return m;
    };
    EXPECT_LT(rel_err(cube, first_crossing(in_cube, 10.0, 20000)), 1e-9) << k;
    EXPECT_LT(rel_err(face, first_crossing(in_box, 10.0, 20000)), 1e-9) << k;
  }
}

TYPED_TEST(PredictDim, AcceleratedPairFallingOntoRestingGrain) {
  // Grain k at rest above resting grain i (dr = r_k - r_i vertical, gap above contact), falling:
  // relative acceleration -g e_y, contact at sqrt(2 gap / g) to 1e-9.
  constexpr int D = TypeParam::value;
  const double S = 1.0;
  for (double g : {1.0, 9.81}) {
    for (double gap : {0.3, 0.1, 1e-2, 1e-3}) {
      const Vec<D> dr = vec<D>(0.0, S + gap), acc = vec<D>(0.0, -g);
      const double t = pair_time_accelerated<D>(dr, Vec<D>::Zero(), acc, S, 1.0);
      EXPECT_LT(rel_err(t, std::sqrt(2.0L * gap / g)), 1e-9) << "g=" << g << " gap=" << gap;
      // Seen from the falling grain (resting one below): acceleration +g e_y.
      const double t2 = pair_time_accelerated<D>(-dr, Vec<D>::Zero(), -acc, S, 1.0);
      EXPECT_LT(rel_err(t2, std::sqrt(2.0L * gap / g)), 1e-9);
    }
  }
}

TYPED_TEST(PredictDim, AcceleratedPairOffCentreMissAndHorizon) {
  constexpr int D = TypeParam::value;
  const double S = 1.0, g = 1.0, b = 0.6, y0 = 1.2;
  // Offset b sideways: contact when the vertical separation is sqrt(S^2 - b^2).
  const Vec<D> dr = D == 3 ? vec<D>(0.6 * b, y0, 0.8 * b) : vec<D>(b, y0);
  const ld want = std::sqrt(2.0L * (y0 - std::sqrt(1.0L - static_cast<ld>(b) * b)) / g);
  EXPECT_LT(rel_err(pair_time_accelerated<D>(dr, Vec<D>::Zero(), vec<D>(0.0, -g), S, 1.0), want),
            1e-9);
  // Thrown down at u: 2 gap / (u + sqrt(u^2 + 2 g gap)).
  const double u = 0.7, gap = 0.2;
  const ld want_u = 2.0L * gap / (u + std::sqrt(static_cast<ld>(u) * u + 2.0L * g * gap));
  EXPECT_LT(rel_err(pair_time_accelerated<D>(vec<D>(0.0, S + gap), vec<D>(0.0, -u), vec<D>(0.0, -g),
                                             S, 1.0),
                    want_u),
            1e-9);
  // Offset beyond S: falls past, never; contact after the horizon: never.
  EXPECT_EQ(pair_time_accelerated<D>(vec<D>(1.01, 1.5), Vec<D>::Zero(), vec<D>(0.0, -g), S, 1.0),
            kNever);
  EXPECT_EQ(pair_time_accelerated<D>(vec<D>(0.0, S + 0.5), Vec<D>::Zero(), vec<D>(0.0, -g), S, 0.9),
            kNever);  // contact at t = 1
  // Overlapping: approaching now, receding never.
  EXPECT_EQ(
      pair_time_accelerated<D>(vec<D>(0.0, S - 1e-14), vec<D>(0.0, -1.0), vec<D>(0.0, -g), S, 1.0),
      0.0);
  EXPECT_EQ(
      pair_time_accelerated<D>(vec<D>(0.0, S - 1e-14), vec<D>(0.0, 1.0), vec<D>(0.0, -g), S, 1.0),
      kNever);
}

TYPED_TEST(PredictDim, AcceleratedPairTouchingAndRecedingIsNoEvent) {
  // A pair just separated (gap 5e-14 S > 0) and receding at 0.25 must not collide now; it falls
  // back at 2 u / g = 0.5. pair_time() says so for the same pair without acceleration.
  constexpr int D = TypeParam::value;
  const Vec<D> dr = vec<D>(0.0, 1.0 + 5e-14), dv = vec<D>(0.0, 0.25), acc = vec<D>(0.0, -1.0);
  EXPECT_EQ(pair_time<D>(dr, dv, 1.0, 1.0, 0.0), kNever);
  const double t = pair_time_accelerated<D>(dr, dv, acc, 1.0, 1.0);
  EXPECT_GT(t, 0.0);
  EXPECT_LT(rel_err(t, 0.5L), 1e-9);
}

TYPED_TEST(PredictDim, AcceleratedPairSmallGapReachesContact) {
  // Falling from rest through a small gap (dense piles): contact at sqrt(2 gap / g).
  constexpr int D = TypeParam::value;
  for (const auto& [g, gap] : {std::pair{9.81, 1e-8}, std::pair{1.0, 1e-10}}) {
    const double t =
        pair_time_accelerated<D>(vec<D>(0.0, 1.0 + gap), Vec<D>::Zero(), vec<D>(0.0, -g), 1.0, 1.0);
    EXPECT_LT(rel_err(t, std::sqrt(2.0L * gap / g)), 1e-4) << "g=" << g << " gap=" << gap;
  }
}
