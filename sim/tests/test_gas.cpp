// Physics of the elastic hard-grain gas, disks (D = 2) and spheres (D = 3): conservation laws, the
// Carnahan-Starling / Henderson pressure, Enskog collision rates and free times (gravity:
// test_gas_gravity.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <utility>
#include <vector>

#include "core/engine.hpp"
#include "core/prepare.hpp"
#include "core/walls.hpp"
#include "helpers.hpp"
#include "io/scene.hpp"
#include "kinetic_theory.hpp"

using namespace chute;
using namespace chute::test;

namespace {

// ---------------------------------------------------------------------------------------------
// Set-up and measurement helpers.

template <int D>
Vec<D> momentum(const State<D>& s) {
  Vec<D> p = Vec<D>::Zero();
  for (int i = 0; i < s.size(); ++i) p += s.mass[i] * s.v[i];
  return p;
}

// Collision log: count and virial after `start`; optionally each grain's free times (intervals
// between its consecutive collisions that start in [start, cut)) and the waits from fixed
// sampling instants (pushed by the driver) to each grain's next collision.
struct GasLog : EventSink {
  GasLog(const std::vector<double>& radius, bool free_times)
      : radius_(radius),
        free_times_(free_times),
        last_(radius.size(), -1.0),
        next_sample_(radius.size(), 0) {}

  double start = 0.0, cut = 1e300;
  long long count = 0;
  double virial = 0.0;                   // sum sigma_ij |J|
  std::vector<double> taus, tau_starts;  // free times and the time each began
  std::vector<double> samples;           // sampling instants
  std::vector<double> waits, wait_starts;

  void sample(double t) { samples.push_back(t); }

  void pair(const PairHit& h) override {
    const double t = h.t, impulse = h.impulse;
    const int i = h.i, j = h.j;
    if (t >= start) {
      ++count;
      virial += (radius_[i] + radius_[j]) * impulse;
    }
    if (!free_times_) return;
    for (int k : {i, j}) {
      if (last_[k] >= start && last_[k] < cut) {
        taus.push_back(t - last_[k]);
        tau_starts.push_back(last_[k]);
      }
      last_[k] = t;
      for (std::size_t s = next_sample_[k]; s < samples.size(); ++s) {
        waits.push_back(t - samples[s]);
        wait_starts.push_back(samples[s]);
      }
      next_sample_[k] = samples.size();
    }
  }

 private:
  std::vector<double> radius_;
  bool free_times_;
  std::vector<double> last_;
  std::vector<std::size_t> next_sample_;
};

// Fraction of x above a threshold, with its statistical error: the larger of the binomial error
// and the spread over `blocks` consecutive time blocks (by the time each sample began).
struct Tail {
  double p = 0.0, err = 0.0;
};
Tail tail_fraction(const std::vector<double>& x, const std::vector<double>& t0, double threshold,
                   double t_begin, double t_end, int blocks = 10) {
  std::vector<double> above(blocks, 0.0), all(blocks, 0.0);
  for (std::size_t k = 0; k < x.size(); ++k) {
    const int b =
        std::clamp(static_cast<int>((t0[k] - t_begin) / (t_end - t_begin) * blocks), 0, blocks - 1);
    all[b] += 1.0;
    if (x[k] > threshold) above[b] += 1.0;
  }
  double na = 0.0, n = 0.0;
  for (int b = 0; b < blocks; ++b) {
    na += above[b];
    n += all[b];
  }
  Tail r;
  r.p = na / n;
  double var = 0.0;
  for (int b = 0; b < blocks; ++b) var += (above[b] / all[b] - r.p) * (above[b] / all[b] - r.p);
  const double block_err = std::sqrt(var / (blocks - 1) / blocks);
  r.err = std::max(block_err, std::sqrt(r.p * (1.0 - r.p) / n));
  return r;
}

double mean(const std::vector<double>& x) {
  double s = 0.0;
  for (double v : x) s += v;
  return s / static_cast<double>(x.size());
}

// Means of x over `blocks` consecutive time blocks (by the time each sample began).
std::vector<double> block_means(const std::vector<double>& x, const std::vector<double>& t0,
                                double t_begin, double t_end, int blocks) {
  std::vector<double> sum(blocks, 0.0), count(blocks, 0.0);
  for (std::size_t k = 0; k < x.size(); ++k) {
    const int b =
        std::clamp(static_cast<int>((t0[k] - t_begin) / (t_end - t_begin) * blocks), 0, blocks - 1);
    sum[b] += x[k];
    count[b] += 1.0;
  }
  for (int b = 0; b < blocks; ++b) sum[b] /= count[b];
  return sum;
}

// Mean of block values and its standard error.
struct Estimate {
  double mean = 0.0, err = 0.0;
};
Estimate mean_and_error(const std::vector<double>& x) {
  Estimate r;
  r.mean = mean(x);
  double var = 0.0;
  for (double v : x) var += (v - r.mean) * (v - r.mean);
  r.err = std::sqrt(var / static_cast<double>((x.size() - 1) * x.size()));
  return r;
}

// ---------------------------------------------------------------------------------------------
// 1. Elastic periodic gas: E_kin and P conserved to round-off over >= 1e6 collisions.

template <int D>
void check_conservation(int n, double phi) {
  const World<D> w = periodic_world<D>(box_side<D>(n, phi), 0.4, 11);
  const State<D> s0 = gas<D>(n, w);
  const double e0 = kinetic(s0);
  const Vec<D> p0 = momentum(s0);
  Engine<D, Mode::free> e(w, s0);
  double de = 0.0, dp = 0.0, t = 0.0;
  while (e.counters.collisions < 1000000) {
    t += 20.0;
    e.run_until(t);
    const State<D> s = e.state();
    de = std::max(de, std::abs(kinetic(s) / e0 - 1.0));
    dp = std::max(dp, (momentum(s) - p0).norm() / n);
  }
  std::printf(
      "[D=%d] %lld collisions in t = %g: max |dE/E| = %.3g (tol 1e-10), max |dP|/N = %.3g (tol "
      "1e-10)\n",
      D, e.counters.collisions, t, de, dp);
  EXPECT_GE(e.counters.collisions, 1000000);
  EXPECT_LT(de, 1e-10);
  EXPECT_LT(dp, 1e-10);
  EXPECT_LT(e.counters.max_overlap, 1e-9);
}

TEST(GasConservation, Disks) { check_conservation<2>(500, 0.5); }
TEST(GasConservation, Spheres) { check_conservation<3>(500, 0.3); }

// ---------------------------------------------------------------------------------------------
// 2. Dense elastic gas: virial pressure vs Carnahan-Starling / Henderson (2%), collision rate vs
// Enskog (3%), after equilibration. Errors from 10 time blocks. (At phi = 0.3 CS itself is 0.26%
// below the more accurate Kolafa-Labik-Malijevsky Z = (1 + phi + phi^2 - 2 phi^3 (1 + phi)/3)/(1 -
// phi)^3.)

template <int D>
void check_pressure(int n, double phi, double warmup, double duration) {
  const World<D> w = periodic_world<D>(box_side<D>(n, phi), 0.4, 21);
  const State<D> s0 = gas<D>(n, w);
  Engine<D, Mode::free> e(w, s0);
  GasLog log(s0.radius, false);
  log.start = warmup;
  e.add_sink(&log, true, false);
  const double kT = 2.0 * kinetic(s0) / (D * n);  // conserved exactly
  const double nd = n / w.L.prod(), z_th = z_theory(D, phi), rate_th = enskog_rate(D, nd, phi, kT);
  const int blocks = 10;
  const double dt = duration / blocks;
  std::vector<double> z, rate;
  double virial = 0.0;
  long long count = 0;
  for (int b = 1; b <= blocks; ++b) {
    e.run_until(warmup + b * dt);
    z.push_back(1.0 + (log.virial - virial) / (D * n * kT * dt));
    rate.push_back(2.0 * static_cast<double>(log.count - count) / (n * dt));
    virial = log.virial;
    count = log.count;
  }
  const Estimate zm = mean_and_error(z), rm = mean_and_error(rate);
  std::printf(
      "[D=%d] phi = %g, kT = %.4f, %lld collisions: Z = %.4f +- %.4f vs %.4f (%+.2f%%, tol 2%%); "
      "rate = %.4f +- %.4f vs Enskog %.4f (%+.2f%%, tol 3%%)\n",
      D, phi, kT, log.count, zm.mean, zm.err, z_th, 100.0 * (zm.mean / z_th - 1.0), rm.mean, rm.err,
      rate_th, 100.0 * (rm.mean / rate_th - 1.0));
  EXPECT_NEAR(zm.mean / z_th, 1.0, 0.02);
  EXPECT_NEAR(rm.mean / rate_th, 1.0, 0.03);
}

TEST(GasPressure, DisksHenderson) { check_pressure<2>(500, 0.4, 20.0, 1000.0); }
TEST(GasPressure, SpheresCarnahanStarling) { check_pressure<3>(500, 0.3, 20.0, 200.0); }

// ---------------------------------------------------------------------------------------------
// 3. Dilute elastic gas. (a) At phi = 0.01 (3D), 0.02 (2D) the mean free time is the Enskog
// 1/Gamma (3%). (b) Free-time distributions in the Boltzmann limit (phi = 0.003 in 3D, 0.002 in
// 2D): the tails of the intervals follow the collision-weighted mixture, and those of the waits
// from fixed instants the Maxwell-weighted one (5% at 2 and 4 mean free times; three standard
// errors, 11-18%, at 6, where 1e5-1e6 samples leave 3-6% errors). The intervals are not one
// exponential: P(tau > 6 <tau>) is more than three standard errors from e^-6, and <wait>/<tau> =
// <lambda><1/lambda> (1 for an exponential) within 1% and more than five standard errors above 1.
// At phi = 0.01-0.02 the long tails fall below the mixture (P(tau > 6 <tau>) by about 7%):
// correlated collisions beyond molecular chaos, a finite-density effect that fades as phi -> 0
// (within 1% at phi = 0.002 in 2D).

struct DiluteRun {
  double kT = 0.0, tau_enskog = 0.0, warmup = 0.0, cut = 0.0;
  std::vector<double> taus, tau_starts, waits, wait_starts;
};

template <int D>
DiluteRun run_dilute(int n, double phi, double h, double duration, bool sample_waits) {
  const World<D> w = periodic_world<D>(box_side<D>(n, phi), h, 31);
  const State<D> s0 = gas<D>(n, w);
  DiluteRun r;
  r.kT = 2.0 * kinetic(s0) / (D * n);
  r.tau_enskog = 1.0 / enskog_rate(D, n / w.L.prod(), phi, r.kT);
  r.warmup = 3.0 * r.tau_enskog;
  const double end = r.warmup + duration;
  r.cut = end - 25.0 * r.tau_enskog;  // every interval or wait begun before the cut has ended
  Engine<D, Mode::free> e(w, s0);
  GasLog log(s0.radius, true);
  log.start = r.warmup;
  log.cut = r.cut;
  e.add_sink(&log, true, false);
  e.run_until(r.warmup);
  const double dt = 0.5 * r.tau_enskog;
  for (double t = r.warmup; sample_waits && t < r.cut; t += dt) {
    e.run_until(t);
    log.sample(t);
  }
  e.run_until(end);
  r.taus = std::move(log.taus);
  r.tau_starts = std::move(log.tau_starts);
  r.waits = std::move(log.waits);
  r.wait_starts = std::move(log.wait_starts);
  return r;
}

template <int D>
void check_mean_free_time(int n, double phi, double h, double duration) {
  const DiluteRun r = run_dilute<D>(n, phi, h, duration, false);
  const double tau = mean(r.taus);
  std::printf(
      "[D=%d] phi = %g, kT = %.4f: %zu free times, <tau> = %.4f vs Enskog %.4f (%+.2f%%, tol 3%%; "
      "g(sigma) = %.4f)\n",
      D, phi, r.kT, r.taus.size(), tau, r.tau_enskog, 100.0 * (tau / r.tau_enskog - 1.0),
      g_contact(D, phi));
  EXPECT_NEAR(tau / r.tau_enskog, 1.0, 0.03);
}

TEST(GasFreeTimes, MeanDisks) { check_mean_free_time<2>(500, 0.02, 3.0, 5000.0); }
TEST(GasFreeTimes, MeanSpheres) { check_mean_free_time<3>(500, 0.01, 1.5, 2000.0); }

template <int D>
void check_free_time_distribution(int n, double phi, double h, double duration) {
  const DiluteRun r = run_dilute<D>(n, phi, h, duration, true);
  const double tau = mean(r.taus);
  const FreeTimeTheory th(D);
  EXPECT_NEAR(th.mean_rel, mean_relative_speed_all(D), 1e-9);  // the mixture's <lambda> is Enskog's
  std::printf("[D=%d] phi = %g: %zu free times, %zu waits, <tau> = %.3f (Enskog %.3f)\n", D, phi,
              r.taus.size(), r.waits.size(), tau, r.tau_enskog);
  for (double x : {2.0, 4.0, 6.0}) {
    const Tail ti = tail_fraction(r.taus, r.tau_starts, x * tau, r.warmup, r.cut);
    const Tail tw = tail_fraction(r.waits, r.wait_starts, x * tau, r.warmup, r.cut);
    const double pi = th.interval_tail(x), pw = th.wait_tail(x);
    const double tol_i = x < 5.0 ? 0.05 * pi : 3.0 * ti.err,
                 tol_w = x < 5.0 ? 0.05 * pw : 3.0 * tw.err;
    std::printf(
        "  x = %g: P(tau > x<tau>) = %.5f +- %.5f vs collision-weighted mixture %.5f (%+.1f%%, tol "
        "%.1f%%), exp(-x) = %.5f; P(wait > x<tau>) = %.5f +- %.5f vs Maxwell-weighted mixture %.5f "
        "(%+.1f%%, tol %.1f%%)\n",
        x, ti.p, ti.err, pi, 100.0 * (ti.p / pi - 1.0), 100.0 * tol_i / pi, std::exp(-x), tw.p,
        tw.err, pw, 100.0 * (tw.p / pw - 1.0), 100.0 * tol_w / pw);
    EXPECT_NEAR(ti.p, pi, tol_i) << "intervals, x = " << x;
    EXPECT_NEAR(tw.p, pw, tol_w) << "waits, x = " << x;
    if (x == 6.0) {
      EXPECT_GT(std::abs(ti.p - std::exp(-x)), 3.0 * ti.err);
    }
  }
  const std::vector<double> bw = block_means(r.waits, r.wait_starts, r.warmup, r.cut, 10);
  const std::vector<double> bt = block_means(r.taus, r.tau_starts, r.warmup, r.cut, 10);
  std::vector<double> ratios;
  for (std::size_t b = 0; b < bw.size(); ++b) ratios.push_back(bw[b] / bt[b]);
  const Estimate ratio = mean_and_error(ratios);
  const double ratio_th =
      th.mean_rel * maxwell_average(D, [](double c) { return 1.0 / mean_relative_speed(D, c); });
  std::printf(
      "  <wait>/<tau> = %.4f +- %.4f vs <lambda><1/lambda> = %.4f (%+.2f%%, tol 1%%; exponential: "
      "1)\n",
      ratio.mean, ratio.err, ratio_th, 100.0 * (ratio.mean / ratio_th - 1.0));
  EXPECT_NEAR(ratio.mean / ratio_th, 1.0, 0.01);
  EXPECT_GT(ratio.mean - 1.0, 5.0 * ratio.err);
}

TEST(GasFreeTimes, DistributionDisks) {
  check_free_time_distribution<2>(500, 0.002, 10.0, 150000.0);
}
TEST(GasFreeTimes, DistributionSpheres) {
  check_free_time_distribution<3>(500, 0.003, 3.0, 15000.0);
}

}  // namespace
