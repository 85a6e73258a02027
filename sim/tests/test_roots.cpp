// Tests for exit_time(A, B, C): every sign branch against long-double closed forms, the stable
// form on tiny gaps (where the naive one fails), the round-off rules for overlaps and apexes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include "core/roots.hpp"

using namespace chute;

namespace {

using ld = long double;

// Real roots of A t^2 + B t + C (A != 0) in long double, lo <= hi; false if complex.
bool roots_ld(ld A, ld B, ld C, ld& lo, ld& hi) {
  const ld disc = B * B - 4 * A * C;
  if (disc < 0) return false;
  const ld q = -0.5L * (B + (B >= 0 ? 1 : -1) * std::sqrt(disc));
  ld r1 = q / A, r2 = q != 0 ? C / q : -B / (2 * A);
  if (r1 > r2) std::swap(r1, r2);
  lo = r1;
  hi = r2;
  return true;
}

double rel_err(double got, ld want) {
  return static_cast<double>(std::fabs((static_cast<ld>(got) - want) / want));
}

// Independent statement of the contract in long double: for f(0) > 0 the first positive root;
// for f(0) <= 0: 0 when moving out, never when f cannot come back down, else the second crossing
// or, if f stays below 0, the vertex.
struct Ref {
  ld t;
  bool apex;
};
Ref reference(ld A, ld B, ld C) {
  const ld inf = std::numeric_limits<ld>::infinity();
  if (C > 0) {
    if (A == 0) return {B < 0 ? -C / B : inf, false};
    ld lo, hi;
    if (!roots_ld(A, B, C, lo, hi)) return {inf, false};
    if (lo > 0) return {lo, false};
    if (hi > 0) return {hi, false};
    return {inf, false};
  }
  if (B < 0 || (B == 0 && A < 0)) return {0, false};
  if (A >= 0) return {inf, false};
  ld lo, hi;
  if (!roots_ld(A, B, C, lo, hi)) return {-B / (2 * A), true};
  return {hi, false};
}

void expect_matches_reference(double A, double B, double C, double tol = 1e-14) {
  const Exit e = exit_time(A, B, C);
  const Ref r = reference(A, B, C);
  const auto abc = [&] {
    std::ostringstream os;
    os << "A=" << A << " B=" << B << " C=" << C;
    return os.str();
  };
  EXPECT_EQ(e.apex, r.apex) << abc();
  if (std::isinf(r.t)) {
    EXPECT_EQ(e.t, kNever) << abc();
  } else if (r.t == 0) {
    EXPECT_EQ(e.t, 0.0) << abc();
  } else {
    EXPECT_LT(rel_err(e.t, r.t), tol)
        << abc() << " got " << e.t << " want " << static_cast<double>(r.t);
  }
}

}  // namespace

TEST(RootsBranches, PositiveCurvaturePositiveGap) {
  // A > 0, C > 0: approaching (B < 0) hits at the smaller root; receding (B >= 0) or missing never.
  expect_matches_reference(1.0, -5.0, 6.0);  // roots 2 and 3
  EXPECT_DOUBLE_EQ(exit_time(1.0, -5.0, 6.0).t, 2.0);
  expect_matches_reference(0.3, -1.7, 0.2);
  EXPECT_EQ(exit_time(1.0, 5.0, 6.0).t, kNever);
  EXPECT_EQ(exit_time(1.0, 0.0, 6.0).t, kNever);
  EXPECT_EQ(exit_time(1.0, -1.0, 6.0).t, kNever);  // discriminant < 0: a miss
  EXPECT_FALSE(exit_time(1.0, -5.0, 6.0).apex);
}

TEST(RootsBranches, LinearPositiveGap) {
  // A = 0, C > 0: -C/B when closing, else never.
  EXPECT_DOUBLE_EQ(exit_time(0.0, -4.0, 3.0).t, 0.75);
  expect_matches_reference(0.0, -0.37, 1.9);
  EXPECT_EQ(exit_time(0.0, 4.0, 3.0).t, kNever);
  EXPECT_EQ(exit_time(0.0, 0.0, 3.0).t, kNever);
}

TEST(RootsBranches, NegativeCurvaturePositiveGap) {
  // A < 0, C > 0: exactly one positive root whatever the sign of B.
  expect_matches_reference(-0.5, 2.0, 1.0);  // moving away first, then falls back
  expect_matches_reference(-0.5, -2.0, 1.0);
  expect_matches_reference(-0.5, 0.0, 1.0);
  EXPECT_DOUBLE_EQ(exit_time(-0.5, 0.0, 2.0).t, 2.0);     // sqrt(2 C / g), g = 1
  EXPECT_NEAR(exit_time(-1.0, 3.0, 4.0).t, 4.0, 1e-15);   // roots -1 and 4
  EXPECT_NEAR(exit_time(-1.0, -3.0, 4.0).t, 1.0, 1e-15);  // roots -4 and 1
}

TEST(RootsBranches, ZeroGap) {
  // C = 0: moving out leaves now; moving in comes back at -B/A only with A < 0.
  EXPECT_EQ(exit_time(1.0, -1.0, 0.0).t, 0.0);
  EXPECT_EQ(exit_time(-1.0, -1.0, 0.0).t, 0.0);
  EXPECT_EQ(exit_time(0.0, -1.0, 0.0).t, 0.0);
  EXPECT_EQ(exit_time(-1.0, 0.0, 0.0).t, 0.0);  // at rest on the boundary, pulled out
  EXPECT_EQ(exit_time(1.0, 1.0, 0.0).t, kNever);
  EXPECT_EQ(exit_time(0.0, 1.0, 0.0).t, kNever);
  EXPECT_EQ(exit_time(1.0, 0.0, 0.0).t, kNever);
  EXPECT_EQ(exit_time(0.0, 0.0, 0.0).t, kNever);
  const Exit back = exit_time(-0.5, 3.0, 0.0);  // thrown up from the floor: lands at 2 v / g
  EXPECT_DOUBLE_EQ(back.t, 6.0);
  EXPECT_FALSE(back.apex);
}

TEST(RootsBranches, NegativeGap) {
  // C < 0 (outside by round-off): out-going leaves now; in-going with A >= 0 never leaves.
  EXPECT_EQ(exit_time(1.0, -1.0, -1e-12).t, 0.0);
  EXPECT_EQ(exit_time(-1.0, -1.0, -1e-12).t, 0.0);
  EXPECT_EQ(exit_time(-1.0, 0.0, -1e-12).t, 0.0);
  EXPECT_EQ(exit_time(1.0, 1.0, -1e-12).t, kNever);
  EXPECT_EQ(exit_time(0.0, 1.0, -1e-12).t, kNever);
  EXPECT_EQ(exit_time(1.0, 0.0, -1e-12).t, kNever);
  expect_matches_reference(-0.5, 1.0, -1e-3);  // comes in and leaves at the later crossing
}

TEST(RootsBranches, RandomCoefficientsMatchLongDoubleReference) {
  // 2e5 random (A, B, C) over 12 decades and all signs, away from tangency.
  std::mt19937_64 gen(12345);
  std::uniform_real_distribution<double> expo(-6.0, 6.0), pick(0.0, 1.0);
  auto coef = [&]() {
    const double u = pick(gen);
    if (u < 0.1) return 0.0;
    const double m = std::pow(10.0, expo(gen));
    return u < 0.55 ? m : -m;
  };
  int checked = 0;
  for (int k = 0; k < 200000; ++k) {
    const double A = coef(), B = coef(), C = coef();
    const ld disc = static_cast<ld>(B) * B - 4.0L * A * C;
    if (A != 0 && std::fabs(disc) < 1e-3L * (static_cast<ld>(B) * B + std::fabs(4.0L * A * C)))
      continue;
    expect_matches_reference(A, B, C, 1e-13);
    ++checked;
    if (testing::Test::HasFailure()) break;
  }
  EXPECT_GT(checked, 150000);
}

TEST(RootsTinyGap, StableFormKeepsAllDigitsWhereNaiveFormLosesThem) {
  // f = t^2 - 2 t + 1e-14: first root 1 - sqrt(1 - 1e-14) ~ 5e-15. Stable: < 1e-12 relative.
  const double A = 1.0, B = -2.0, C = 1e-14;
  const ld want = 2.0L * C / (2.0L + std::sqrt(4.0L - 4.0L * C));
  const double stable = exit_time(A, B, C).t;
  const double naive = (-B - std::sqrt(B * B - 4.0 * A * C)) / (2.0 * A);
  EXPECT_LT(rel_err(stable, want), 1e-12);
  EXPECT_GT(rel_err(naive, want), 1e-4);  // 12 of 16 digits gone
  // One more decade down in C the naive difference cancels to nothing at all.
  const double C2 = 1e-17;
  const ld want2 = 2.0L * C2 / (2.0L + std::sqrt(4.0L - 4.0L * C2));
  const double naive2 = (-B - std::sqrt(B * B - 4.0 * A * C2)) / (2.0 * A);
  EXPECT_EQ(naive2, 0.0);
  EXPECT_LT(rel_err(exit_time(A, B, C2).t, want2), 1e-12);
}

TEST(RootsTinyGap, TinyGapsAcrossScalesAndCurvatures) {
  // Gaps 1e-10 .. 1e-300 with A of either sign: the first root C / |B| (1 + O(C)) to 1e-12.
  for (double A : {1.0, -1.0, 0.0, 1e-3, -1e3}) {
    for (double C : {1e-10, 1e-14, 1e-20, 1e-100, 1e-300}) {
      const double B = -2.0;
      const ld want = A == 0 ? C / 2.0L : 2.0L * C / (2.0L + std::sqrt(4.0L - 4.0L * A * C));
      EXPECT_LT(rel_err(exit_time(A, B, C).t, want), 1e-12) << "A=" << A << " C=" << C;
    }
  }
}

TEST(RootsOverlap, OverlappingAndApproachingCollideNow) {
  // Pair: f = |dr + dv t|^2 - s^2 with |dr| < s by round-off and dr.dv < 0.
  const Exit e = exit_time(1.0, -2.0 * 1e-3, -1e-14);
  EXPECT_EQ(e.t, 0.0);
  EXPECT_FALSE(e.apex);
}

TEST(RootsOverlap, OverlappingAndRecedingNeverCollide) {
  const Exit e = exit_time(1.0, 2.0 * 1e-3, -1e-14);
  EXPECT_EQ(e.t, kNever);
  EXPECT_FALSE(e.apex);
  EXPECT_EQ(exit_time(1.0, 0.0, -1e-14).t, kNever);  // tangential motion: moves out of overlap
}

TEST(RootsApex, SlowRiseInsideFloorTurnsAroundAtApex) {
  // Gap y - r = -d (inside by d), velocity v up, gravity g: f = -g/2 t^2 + v t - d.
  // v < sqrt(2 g d): never reaches the surface, apex at v / g.
  const double g = 9.81, d = 1e-10;
  const double vc = std::sqrt(2.0 * g * d);
  for (double v : {0.0, 1e-9, 0.5 * vc, 0.999 * vc}) {
    const Exit e = exit_time(-0.5 * g, v, -d);
    if (v == 0.0) {
      EXPECT_EQ(e.t, 0.0);  // at rest inside and pulled further in: resolve now
      continue;
    }
    EXPECT_TRUE(e.apex) << "v=" << v;
    EXPECT_LT(rel_err(e.t, static_cast<ld>(v) / g), 1e-15) << "v=" << v;
  }
}

TEST(RootsApex, FastRiseInsideFloorLeavesAtLaterCrossing) {
  // v > sqrt(2 g d): comes out, flies and falls back: the later root (v + sqrt(v^2 - 2 g d)) / g.
  const double g = 9.81, d = 1e-10;
  const double vc = std::sqrt(2.0 * g * d);
  for (double v : {1.001 * vc, 2.0 * vc, 1e-3, 1.0}) {
    const Exit e = exit_time(-0.5 * g, v, -d);
    const ld V = v, G = g, Dd = d;
    const ld want = (V + std::sqrt(V * V - 2 * G * Dd)) / G;
    EXPECT_FALSE(e.apex) << "v=" << v;
    EXPECT_LT(rel_err(e.t, want), 1e-13) << "v=" << v;
    EXPECT_GT(e.t, v / g);  // after the apex
  }
}
