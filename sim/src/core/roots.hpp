// One root solver for every event: first t >= 0 at which f(t) = A t^2 + B t + C leaves the
// allowed side f >= 0 (pairs: f = |dr|^2 - s^2; walls: f = gap; cell boxes: f = distance to face).
#pragma once
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace chute {

inline constexpr double kNever = std::numeric_limits<double>::infinity();

struct Exit {
  double t = kNever;
  bool apex = false;  // f < 0 already and turns back before reaching 0: resolve at the apex
};

// Stable form: roots q/A and C/q with q = -(B + sign(B) sqrt(B^2 - 4AC))/2, never the
// difference of two nearly equal numbers. Round-off rules (docs/model.md, "Numerical hazards"):
//  f <= 0 and moving out (B < 0, or B = 0 with A < 0): leave now (t = 0);
//  f < 0 and moving in: the later crossing if f turns back down, else never, or the apex.
[[gnu::always_inline]] inline Exit exit_time(double A, double B, double C) {
  if (C <= 0.0) {
    if (B < 0.0 || (B == 0.0 && A < 0.0)) return {0.0, false};
    if (A >= 0.0) return {};
    const double disc = B * B - 4.0 * A * C;
    if (disc < 0.0) return {-B / (2.0 * A), true};
    const double q = -0.5 * (B + std::sqrt(disc));
    return {q / A, false};
  }
  if (A == 0.0) return B < 0.0 ? Exit{-C / B, false} : Exit{};
  const double disc = B * B - 4.0 * A * C;
  if (A > 0.0) {
    if (B >= 0.0 || disc < 0.0) return {};
    const double q = 0.5 * (-B + std::sqrt(disc));
    return {C / q, false};
  }
  // A < 0, C > 0: exactly one positive root.
  if (B > 0.0) {
    const double q = -0.5 * (B + std::sqrt(disc));
    return {q / A, false};
  }
  const double q = 0.5 * (-B + std::sqrt(disc));
  return {C / q, false};
}

// exit_time() for a convex f (A = |dv|^2 >= 0, B = 2b, C): the pair case, branch-free so that the
// half of all pairs that recede cost no mispredicted branch. Same stable form, same numbers.
[[gnu::always_inline]] inline double pair_exit_time(double v2, double b, double C) {
  const double disc = b * b - v2 * C;
  const double t = std::max(C / (std::sqrt(std::max(disc, 0.0)) - b), 0.0);
  const std::uint64_t hit = -static_cast<std::uint64_t>((b < 0.0) & (disc >= 0.0));
  return std::bit_cast<double>((std::bit_cast<std::uint64_t>(t) & hit) |
                               (std::bit_cast<std::uint64_t>(kNever) & ~hit));
}

}  // namespace chute
