// Slab profiles along y: phi = sum V_in/V_slab, u = <v>, dv_a^2 = <v_a^2> - <v_a>^2 (weights m
// V_in/V), P_ab = sum m w c_a c_b/(V_slab N_s) + sum_coll f r_ij,a J_i,b/(V_slab T), a_y = u_y
// du_y/dy; with a block length, phi and u_y per time block too (profile_blocks.hpp).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "observers/observer.hpp"
#include "observers/profile_blocks.hpp"

namespace chute {

namespace bins {

// Calls f(k, a, b) for every bin k that [lo, hi] overlaps, [a, b] the overlap in the interval's
// own coordinates. Bins have edges k * width (the last one ends at L); a periodic axis wraps.
template <class F>
void for_each_overlap(double lo, double hi, double width, int nbins, double L, bool periodic,
                      F&& f) {
  if (!periodic) {
    lo = std::max(lo, 0.0);
    hi = std::min(hi, L);
  }
  if (!(hi > lo)) return;
  const long long p0 = periodic ? static_cast<long long>(std::floor(lo / L)) : 0;
  const long long p1 = periodic ? static_cast<long long>(std::floor(hi / L)) : 0;
  for (long long p = p0; p <= p1; ++p) {
    const double base = static_cast<double>(p) * L;
    const int k0 = std::clamp(static_cast<int>(std::floor((lo - base) / width)), 0, nbins - 1);
    const int k1 = std::clamp(static_cast<int>(std::floor((hi - base) / width)), 0, nbins - 1);
    for (int k = k0; k <= k1; ++k) {
      const double a = std::max(lo, base + k * width);
      const double b = std::min(hi, base + (k + 1 == nbins ? L : (k + 1) * width));
      if (b > a) f(k, a, b);
    }
  }
}

// The bin holding coordinate x (wrapped on a periodic axis, clamped otherwise).
inline int bin_of(double x, double width, int nbins, double L, bool periodic) {
  if (periodic) x -= L * std::floor(x / L);
  return std::clamp(static_cast<int>(std::floor(x / width)), 0, nbins - 1);
}

// Number of bins of `width` covering [0, L] (the last one may be shorter).
inline int count(double L, double width) {
  return std::max(1, static_cast<int>(std::ceil(L / width - 1e-9)));
}

// Volume of a grain of radius R below the plane at height z above its centre: spherical cap
// pi h^2 (3R - h)/3 with h = z + R (3D), circular segment R^2 acos(-z/R) + z sqrt(R^2 - z^2) (2D).
template <int D>
double volume_below(double z, double R) {
  constexpr double pi = 3.14159265358979323846;
  if (z <= -R) return 0.0;
  if (z >= R) return grain_volume<D>(R);
  if constexpr (D == 3) {
    const double h = z + R;
    return pi * h * h * (3.0 * R - h) / 3.0;
  } else {
    return R * R * std::acos(-z / R) + z * std::sqrt(R * R - z * z);
  }
}

// Calls f(k, w) for every bin k the segment [x0, x1] crosses, w the fraction of its length in k
// (all of it in the bin of x0 when the segment is shorter than 1e-12 of a bin).
template <class F>
void split_segment(double x0, double x1, double width, int nbins, double L, bool periodic, F&& f) {
  const double lo = std::min(x0, x1), hi = std::max(x0, x1), len = hi - lo;
  if (len <= 1e-12 * width) {
    f(bin_of(0.5 * (lo + hi), width, nbins, L, periodic), 1.0);
    return;
  }
  for_each_overlap(lo, hi, width, nbins, L, periodic,
                   [&](int k, double a, double b) { f(k, (b - a) / len); });
}

}  // namespace bins

// Raw weighted moments per slab, about a shift s (the first velocity seen there) against round-off.
template <int D>
struct SlabMoments {
  double w = 0.0, vol = 0.0;         // sum m w, sum V_in
  double m1[D] = {}, m2[D][D] = {};  // sum m w c_a, sum m w c_a c_b, c = v - s
  double m3y = 0.0, m4y = 0.0;       // sum m w c_y^3, c_y^4
  double shift[D] = {};
  bool shifted = false;
  std::int64_t count = 0;  // grain samples that touched the slab
};

// Visits the doubles of a slab's sums in a fixed order (M const or not): checkpoint packing.
template <int D, class S, class F>
void for_each_sum(S& M, F&& f) {
  f(M.w);
  f(M.vol);
  for (int a = 0; a < D; ++a) f(M.m1[a]);
  for (int a = 0; a < D; ++a)
    for (int b = 0; b < D; ++b) f(M.m2[a][b]);
  f(M.m3y);
  f(M.m4y);
  for (int a = 0; a < D; ++a) f(M.shift[a]);
}

// The finished profiles (NaN where a slab saw no mass); pressures are D x D row-major per slab.
struct ProfilesResult {
  int nslab = 0, dim = 0;
  std::int64_t n_samples = 0;
  std::vector<double> y, phi, velocity, fluctuation, kurtosis_vy, acceleration_y;
  std::vector<double> pressure_kinetic, pressure_collisional, pressure;
  std::vector<std::int64_t> samples;
};

template <int D>
class Profiles : public Observer<D> {
 public:
  Profiles(const ProfilesSpec& spec, const Window<D>& w);
  std::string name() const override { return "profiles"; }
  bool wants_pairs() const override { return true; }
  std::vector<double> sample_times() const override { return regular_times(t0_, T_, every_); }
  void sample(double t, const State<D>& s) override;
  void pair(const PairHit& h) override;
  void write(H5Writer& w, const std::string& group) const override;
  void save(H5Writer& w, const std::string& group) const override;
  void load(const H5Reader& r, const std::string& group) override;
  ProfilesResult result() const;
  std::optional<ProfileBlocksResult> blocks_result() const;  // none without a block length

 private:
  std::vector<double> slab_volumes() const;
  std::vector<double> shifts_y() const;

  double dy_, every_, t0_, T_, Ly_, area_ = 1.0;
  int nslab_;
  bool periodic_;
  std::vector<SlabMoments<D>> m_;
  std::vector<double> coll_;  // sum f r_ij,a J_i,b, nslab x D x D
  std::int64_t n_samples_ = 0;
  std::optional<ProfileBlocks> blocks_;
};

}  // namespace chute
