// Counter-based random numbers: a draw is a pure function of (seed, stream, grain, counter),
// so runs are reproducible bit for bit and resumable without generator state.
#pragma once
#include <cmath>
#include <cstdint>

namespace chute {

enum class Stream : std::uint64_t {
  radius = 1,
  position = 2,
  velocity = 3,
  sieve = 4,
  reentry = 5
};

inline std::uint64_t mix64(std::uint64_t x) {  // splitmix64 finaliser
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

inline std::uint64_t draw_bits(std::uint64_t seed, Stream s, std::uint64_t grain,
                               std::uint64_t counter) {
  std::uint64_t h = mix64(seed ^ mix64(static_cast<std::uint64_t>(s) * 0x632BE59BD9B4E019ull));
  h = mix64(h ^ grain);
  return mix64(h ^ (counter * 0xD1B54A32D192ED03ull));
}

// Uniform in [0, 1).
inline double uniform(std::uint64_t seed, Stream s, std::uint64_t grain, std::uint64_t counter) {
  return static_cast<double>(draw_bits(seed, s, grain, counter) >> 11) * 0x1.0p-53;
}

// Standard normal (Box-Muller on two consecutive counters).
inline double normal(std::uint64_t seed, Stream s, std::uint64_t grain, std::uint64_t counter) {
  const double u1 = 1.0 - uniform(seed, s, grain, 2 * counter);
  const double u2 = uniform(seed, s, grain, 2 * counter + 1);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

}  // namespace chute
