// The elastic hard-grain gas under gravity in a closed box, disks (D = 2) and spheres (D = 3):
// E_kin + E_pot conserved, the faces carry the weight, and the barometric law of the upper part.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <utility>
#include <vector>

#include "core/engine.hpp"
#include "core/walls.hpp"
#include "helpers.hpp"
#include "kinetic_theory.hpp"

using namespace chute;
using namespace chute::test;

namespace {

template <int D>
Vec<D> momentum(const State<D>& s) {
  Vec<D> p = Vec<D>::Zero();
  for (int i = 0; i < s.size(); ++i) p += s.mass[i] * s.v[i];
  return p;
}

// ---------------------------------------------------------------------------------------------
// 4. Elastic gas under gravity in a closed box (all faces reflecting): E_kin + E_pot conserved,
// the floor and lid together carry the weight, and the density of the dilute upper part follows
// the barometric law with kT from the mean kinetic energy.
//
// Hydrostatic equilibrium at uniform temperature: ln n(y) + beta mu_ex(n(y)) + m g y/kT = const
// (local density approximation; the scale height kT/(m g) is 10-14 a here). In the dilute limit
// beta mu_ex -> 2 B2 n -> 0 and n ~ exp(-m g y/kT); but at phi = 0.03 beta mu_ex = 0.24 (3D), so
// the fit takes psi(y) = ln n(y) + beta mu_ex(phi_eff(y)) and compares its slope with -m g/kT (5%).
// The first-order term is exact when the centre density n is counted in the region the centres can
// reach, A' = prod over the other axes of (L_a - 2a), and the excluded volume of a grain is
// averaged over that region: beta mu_ex = n <|B_sigma(r) cap A'|>, |B_sigma| = 2 B2, which for d
// uniform in the ball |d| < sigma is 2 B2 <(1 - |d_x|/s_x)(1 - |d_z|/s_z)> with s_a = L_a - 2a:
//   3D <|d_x|> = 3 sigma/8, <|d_x||d_z|> = (3 sigma^2/5) <|u_x u_z|>_sphere = 2 sigma^2/(5 pi),
//      factor = 1 - (3 sigma/8)(1/s_x + 1/s_z) + 2 sigma^2/(5 pi s_x s_z);
//   2D <|d_x|> = 4 sigma/(3 pi), factor = 1 - 4 sigma/(3 pi s_x).
// So phi_eff = factor * n v_grain; CS (3D) and Henderson (2D) carry it to higher order. The fit
// covers the slabs (2a thick) from the first with phi_eff < 0.05 up to the lid, weighted by counts;
// its error comes from 10 time blocks.
// The grains start uniform in the box at kT = 1 and fall, so kT ~ m g L_y/(D + 2) after mixing.
// N = 150-200 keeps the microcanonical bias (a high grain takes m g y from the others' kinetic
// energy E_kin ~ N kT: relative slope change ~ m g (y - <y>)/((D/2 + 1) N kT)) below 0.5%.
// Momentum: the faces give the grains P_y(T) - P_y(0) + N m g T in y over a run of length T.

template <int D>
double wall_factor(const Vec<D>& L) {
  if constexpr (D == 3) {
    const double sx = L[0] - 2.0, sz = L[2] - 2.0;
    return 1.0 - 3.0 * kSigma / 8.0 * (1.0 / sx + 1.0 / sz) +
           2.0 * kSigma * kSigma / (5.0 * kPi * sx * sz);
  } else {
    return 1.0 - 4.0 * kSigma / (3.0 * kPi * (L[0] - 2.0));
  }
}

struct Fit {
  double slope = 0.0, intercept = 0.0;
};
Fit weighted_line(const std::vector<double>& x, const std::vector<double>& y,
                  const std::vector<double>& w) {
  double sw = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sw += w[k];
    sx += w[k] * x[k];
    sy += w[k] * y[k];
    sxx += w[k] * x[k] * x[k];
    sxy += w[k] * x[k] * y[k];
  }
  Fit f;
  f.slope = (sw * sxy - sx * sy) / (sw * sxx - sx * sx);
  f.intercept = (sy - f.slope * sx) / sw;
  return f;
}

template <int D>
void check_barometric(int n, const Vec<D>& L, double h, double warmup, double duration,
                      double phi_max) {
  World<D> w;
  w.L = L;
  w.g = 1.0;
  w.h = h;
  w.seed = 41;
  for (int a = 0; a < D; ++a)
    for (int side = 0; side < 2; ++side) {
      Face f;
      f.kind = WallKind::reflecting;
      f.axis = a;
      f.side = side;
      w.faces.push_back(f);
    }
  const State<D> s0 = gas<D>(n, w);
  auto energy = [&](const State<D>& s) {
    double e = kinetic(s);
    for (int i = 0; i < s.size(); ++i) e += s.mass[i] * w.g * s.r[i][1];
    return e;
  };
  const double e0 = energy(s0), py0 = momentum(s0)[1];
  Engine<D, Mode::gravity> e(w, s0);
  e.run_until(warmup);

  // Centre counts in slabs of 2a between y = a and L_y - a, in `blocks` time blocks.
  const double bin = 2.0, dt = 0.5;
  const int nbins = static_cast<int>((L[1] - 2.0) / bin), blocks = 10;
  std::vector<std::vector<double>> counts(blocks, std::vector<double>(nbins, 0.0));
  double two_k = 0.0, de = 0.0;
  long long samples = 0;
  const long long total = static_cast<long long>(duration / dt);
  for (long long k = 1; k <= total; ++k) {
    e.run_until(warmup + k * dt);
    const State<D> s = e.state();
    de = std::max(de, std::abs(energy(s) / e0 - 1.0));
    const int b = static_cast<int>((k - 1) * blocks / total);
    for (int i = 0; i < n; ++i) {
      const int j = static_cast<int>((s.r[i][1] - 1.0) / bin);
      if (j >= 0 && j < nbins) counts[b][j] += 1.0;
      two_k += s.mass[i] * s.v[i].squaredNorm();
    }
    ++samples;
  }
  const double kT = two_k / (D * n * samples);
  const double t_total = warmup + duration;
  const double faces_y = -(e.tally[2].momentum[1] + e.tally[3].momentum[1]);
  const double weight = momentum(e.state())[1] - py0 + n * w.g * t_total;

  double area = 1.0;
  for (int a = 0; a < D; ++a)
    if (a != 1) area *= L[a] - 2.0;
  const double factor = wall_factor<D>(L), v1 = grain_volume<D>(1.0);
  auto slopes = [&](const std::vector<double>& c, double nsamp, double& raw) {
    std::vector<double> y, psi, lnn, wt;
    bool upper = false;
    for (int j = 0; j < nbins; ++j) {
      const double nd = c[j] / (nsamp * area * bin), phi_eff = factor * nd * v1;
      upper = upper || phi_eff < phi_max;
      if (!upper || c[j] <= 0.0) continue;
      y.push_back(1.0 + (j + 0.5) * bin);
      lnn.push_back(std::log(nd));
      psi.push_back(std::log(nd) + mu_excess(D, phi_eff));
      wt.push_back(c[j]);
    }
    raw = weighted_line(y, lnn, wt).slope;
    return weighted_line(y, psi, wt).slope;
  };
  std::vector<double> all(nbins, 0.0);
  std::vector<double> block_slopes;
  for (int b = 0; b < blocks; ++b) {
    double raw = 0.0;
    block_slopes.push_back(slopes(counts[b], static_cast<double>(samples) / blocks, raw));
    for (int j = 0; j < nbins; ++j) all[j] += counts[b][j];
  }
  double raw = 0.0;
  const double slope = slopes(all, static_cast<double>(samples), raw), expected = -w.g / kT;
  double var = 0.0;
  for (double s : block_slopes) var += (s - slope) * (s - slope);
  const double err = std::sqrt(var / (blocks - 1) / blocks);

  std::printf("[D=%d] %d grains, box", D, n);
  for (int a = 0; a < D; ++a) std::printf(" %g", L[a]);
  std::printf(
      ", %lld collisions: max |dE/E| = %.3g (tol 1e-9); "
      "face impulse / (N m g T + dP_y) - 1 = %.3g (tol 1e-9)\n",
      e.counters.collisions, de, faces_y / weight - 1.0);
  std::printf(
      "  kT = %.4f: fitted slope of ln n + beta mu_ex = %.5f +- %.5f vs -m g/kT = %.5f (%+.2f%%, "
      "tol 5%%); "
      "of ln n alone %.5f (%+.2f%%)\n",
      kT, slope, err, expected, 100.0 * (slope / expected - 1.0), raw,
      100.0 * (raw / expected - 1.0));
  EXPECT_LT(de, 1e-9);
  EXPECT_NEAR(faces_y / weight, 1.0, 1e-9);
  EXPECT_NEAR(slope / expected, 1.0, 0.05);
}

TEST(GasGravity, Disks) { check_barometric<2>(150, Vec<2>(300.0, 60.0), 1.0, 200.0, 2000.0, 0.05); }
TEST(GasGravity, Spheres) {
  check_barometric<3>(200, Vec<3>(20.0, 60.0, 20.0), 1.0, 200.0, 1500.0, 0.05);
}

}  // namespace
