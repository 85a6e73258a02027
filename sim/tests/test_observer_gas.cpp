// Collision-times observer on a dilute elastic periodic gas (D = 2, 3), read back through HDF5: the
// mean free time of its log-binned histogram is Enskog's, and its free-time tails are the
// collision-weighted mixture.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/engine.hpp"
#include "core/prepare.hpp"
#include "helpers.hpp"
#include "io/h5_reader.hpp"
#include "io/h5_writer.hpp"
#include "kinetic_theory.hpp"
#include "observers/collision_times.hpp"

using namespace chute;
using namespace chute::test;

namespace {

const std::string kGroup = "/observers/collision_times";

// Free times: FreeTimeTheory (kinetic_theory.hpp); in units of the mean, with l = lambda/<lambda>,
// P(tau > x <tau>) = <l e^(-x l)>, not a single exponential e^-x.

// ---------------------------------------------------------------------------------------------
// Set-up (as in test_gas.cpp): N monodisperse grains in a periodic box at packing fraction phi.

// ---------------------------------------------------------------------------------------------
// The observer's histograms of one run, read back from its HDF5 output.
//
// Interval rule: an interval counts iff it starts at t_s >= t0 and ends at t_e <= t0 + T, in the
// block of t_e. Intervals ending in block 0 are therefore missing those longer than the time since
// t0 (the long ones are under-counted), but in every later block all intervals shorter than one
// block T/B are counted. Only blocks 1 .. B-1 are used: no window correction. T/B is >= 27 Enskog
// times for the distributions (P(tau > 27 <tau>) ~ 3e-10) and >= 12 for the means (block 1 may lose
// P(tau > 12 <tau>) ~ 3e-5 of its intervals, < 5e-5 of the mean over all blocks).
struct Observed {
  int dim = 0;
  double phi = 0.0, kT = 0.0, tau_enskog = 0.0;
  int blocks = 0, nlog = 0, nlin = 0;
  std::vector<double> log_edges, lin_edges;
  std::vector<std::int64_t> log_counts, log_under, log_over, lin_counts, lin_over;
};

template <int D>
Observed observe_gas(int n, double phi, double h, double duration, int blocks) {
  const double side = box_side<D>(n, phi);
  const World<D> w = periodic_world<D>(side, h, 31);
  const State<D> s0 = gas<D>(n, w);
  Observed r;
  r.dim = D;
  r.phi = phi;
  r.kT = 2.0 * kinetic(s0) / (D * n);  // conserved exactly
  r.tau_enskog = 1.0 / enskog_rate(D, n / w.L.prod(), phi, r.kT);
  r.blocks = blocks;

  // One region, the whole box (centres are wrapped into [0, L)). Log bins 20 per decade from 1e-6
  // to 1e2 Enskog times; linear bins of 0.01 Enskog times up to 30.
  CollisionTimesSpec spec;
  spec.regions = {{"box", {0.0, side}, {0.0, side}}};
  spec.tau_min = 1e-6 * r.tau_enskog;
  spec.tau_max = 1e2 * r.tau_enskog;
  spec.per_decade = 20;
  spec.linear_max = 30.0 * r.tau_enskog;
  spec.linear_bins = 3000;
  spec.blocks = blocks;
  const double t0 = 3.0 * r.tau_enskog;  // warm-up
  CollisionTimes<D> obs(spec, Window<D>{t0, duration, w, n});
  Engine<D, Mode::free> e(w, s0);
  e.add_sink(&obs, true, true);
  e.run_until(t0 + duration);

  const std::string file =
      (std::filesystem::temp_directory_path() /
       ("chute_observer_gas_" + std::to_string(::getpid()) + "_" + std::to_string(D) + ".h5"))
          .string();
  {
    H5Writer out(file);
    obs.write(out, kGroup);
    out.commit();
  }
  std::vector<hsize_t> dims;
  r.log_edges = read_doubles(file, kGroup + "/tau_log_edges");
  r.lin_edges = read_doubles(file, kGroup + "/tau_lin_edges");
  r.log_counts = read_int64s(file, kGroup + "/box/tau_log_counts", &dims);
  EXPECT_EQ(dims, (std::vector<hsize_t>{static_cast<hsize_t>(blocks), r.log_edges.size() - 1}));
  r.log_under = read_int64s(file, kGroup + "/box/tau_log_underflow");
  r.log_over = read_int64s(file, kGroup + "/box/tau_log_overflow");
  r.lin_counts = read_int64s(file, kGroup + "/box/tau_lin_counts", &dims);
  EXPECT_EQ(dims, (std::vector<hsize_t>{static_cast<hsize_t>(blocks), r.lin_edges.size() - 1}));
  r.lin_over = read_int64s(file, kGroup + "/box/tau_lin_overflow");
  std::filesystem::remove(file);
  r.nlog = static_cast<int>(r.log_edges.size()) - 1;
  r.nlin = static_cast<int>(r.lin_edges.size()) - 1;
  return r;
}

// Mean of block values and its standard error.
struct Estimate {
  double mean = 0.0, err = 0.0;
};
Estimate mean_and_error(const std::vector<double>& x) {
  Estimate r;
  for (double v : x) r.mean += v;
  r.mean /= static_cast<double>(x.size());
  double var = 0.0;
  for (double v : x) var += (v - r.mean) * (v - r.mean);
  r.err = std::sqrt(var / static_cast<double>((x.size() - 1) * x.size()));
  return r;
}

// Mean free time from the log bins, centre of bin [e_k, e_k+1] the geometric sqrt(e_k e_k+1);
// underflow (tau < 1e-6 Enskog times) counts as 0, overflow must be empty. Per-block means over
// blocks 1 .. B-1. scatter: the sampling error of the geometric-centre mean about the sample mean,
// relative. An interval in bin k sits at ln tau ~ uniform over the bin's log-width h, so tau - c_k
// has variance ~ c_k^2 h^2/12 and
//   scatter = sqrt(sum_k n_k c_k^2 h^2/12)/(N <tau>) ~ (h/sqrt(12)) sqrt(<tau^2>/N)/<tau>, 1.5e-4
//   at N = 1e5.
struct MeanResult {
  Estimate log, lin;  // log bins (geometric centres); linear bins (arithmetic centres)
  long long count = 0, under = 0, over = 0;
  double scatter = 0.0;
};
MeanResult mean_free_time(const Observed& o) {
  MeanResult m;
  std::vector<double> log_means, lin_means;
  double var = 0.0;
  for (int b = 1; b < o.blocks; ++b) {
    double s = 0.0, c = static_cast<double>(o.log_under[b] + o.log_over[b]);
    for (int k = 0; k < o.nlog; ++k) {
      const double n = static_cast<double>(o.log_counts[static_cast<std::size_t>(b) * o.nlog + k]);
      const double centre = std::sqrt(o.log_edges[k] * o.log_edges[k + 1]);
      const double h = std::log(o.log_edges[k + 1] / o.log_edges[k]);
      s += n * centre;
      c += n;
      var += n * centre * centre * h * h / 12.0;
    }
    log_means.push_back(s / c);
    m.count += static_cast<long long>(c);
    m.under += o.log_under[b];
    m.over += o.log_over[b];
    double sl = 0.0, cl = static_cast<double>(o.lin_over[b]);
    for (int k = 0; k < o.nlin; ++k) {
      const double n = static_cast<double>(o.lin_counts[static_cast<std::size_t>(b) * o.nlin + k]);
      sl += n * 0.5 * (o.lin_edges[k] + o.lin_edges[k + 1]);
      cl += n;
    }
    lin_means.push_back(sl / cl);
  }
  m.log = mean_and_error(log_means);
  m.lin = mean_and_error(lin_means);
  m.scatter = std::sqrt(var) / (static_cast<double>(m.count) * m.log.mean);
  return m;
}

// Binning error of the geometric-centre mean, for the mixture P(tau) with mean tau_th on these
// edges:
//   eps = sum_k sqrt(e_k e_k+1) [S(e_k) - S(e_k+1)]/tau_th - 1,  S(t) = P(tau > t) = <l e^(-l
//   t/tau_th)>.
// For a density smooth on the bin scale eps ~ h^2/24 with h = ln 10/20 the log-width of a bin: ~
// +5e-4.
double log_binning_error(const FreeTimeTheory& th, const std::vector<double>& edges,
                         double tau_th) {
  double s = 0.0;
  for (std::size_t k = 0; k + 1 < edges.size(); ++k)
    s += std::sqrt(edges[k] * edges[k + 1]) *
         (th.interval_tail(edges[k] / tau_th) - th.interval_tail(edges[k + 1] / tau_th));
  return s / tau_th - 1.0;
}

// Fraction of intervals longer than t from the linear bins (overflow included; the bin holding t
// split in proportion, counts taken uniform across a bin of 0.01 Enskog times), over blocks 1 ..
// B-1, with its error: the larger of the spread over those blocks and the binomial error.
struct Tail {
  double p = 0.0, err = 0.0;
};
Tail tail_fraction(const Observed& o, double t) {
  std::vector<double> fractions;
  double above_all = 0.0, all = 0.0;
  const double width = o.lin_edges[1] - o.lin_edges[0];
  for (int b = 1; b < o.blocks; ++b) {
    double above = static_cast<double>(o.lin_over[b]), n = above;
    for (int k = 0; k < o.nlin; ++k) {
      const double c = static_cast<double>(o.lin_counts[static_cast<std::size_t>(b) * o.nlin + k]);
      n += c;
      above += c * std::clamp((o.lin_edges[k + 1] - t) / width, 0.0, 1.0);
    }
    fractions.push_back(above / n);
    above_all += above;
    all += n;
  }
  Tail r;
  r.p = above_all / all;
  const Estimate spread = mean_and_error(fractions);
  r.err = std::max(spread.err, std::sqrt(r.p * (1.0 - r.p) / all));
  return r;
}

// ---------------------------------------------------------------------------------------------
// 1. Mean free time (phi = 0.02 in 2D, 0.01 in 3D, where g(sigma) = 1.03): the log-binned mean is
// within 3% of Enskog's 1/Gamma; log/linear - 1 is the computed binning error within 3 x its
// sampling scatter (the linear bins, 0.01 Enskog times wide, are exact to ~1e-5).

template <int D>
void check_mean(int n, double phi, double h, double duration, int blocks) {
  const Observed o = observe_gas<D>(n, phi, h, duration, blocks);
  const MeanResult m = mean_free_time(o);
  const FreeTimeTheory th(D);
  const double eps = log_binning_error(th, o.log_edges, o.tau_enskog);
  const double rel_lin = m.log.mean / m.lin.mean - 1.0;
  std::printf(
      "[D=%d] phi = %g, kT = %.4f, g(sigma) = %.4f: %lld intervals (underflow %lld, overflow "
      "%lld)\n"
      "  <tau> log bins = %.4f +- %.4f vs Enskog %.4f (%+.2f%%, tol 3%%); geometric-centre binning "
      "error "
      "%+.4f%%; log/linear - 1 = %+.4f%% (tol binning error +- %.4f%%)\n",
      D, phi, o.kT, g_contact(D, phi), m.count, m.under, m.over, m.log.mean, m.log.err,
      o.tau_enskog, 100.0 * (m.log.mean / o.tau_enskog - 1.0), 100.0 * eps, 100.0 * rel_lin,
      300.0 * m.scatter);
  EXPECT_NEAR(th.mean_rel, mean_relative_speed_all(D), 1e-9);  // the mixture's <lambda> is Enskog's
  EXPECT_GT(m.count, 30000);
  EXPECT_EQ(m.over, 0);
  EXPECT_NEAR(m.log.mean / o.tau_enskog, 1.0, 0.03);
  EXPECT_NEAR(rel_lin, eps, 3.0 * m.scatter);
}

TEST(ObserverGas, MeanFreeTimeDisks) { check_mean<2>(500, 0.02, 3.0, 5000.0, 11); }
TEST(ObserverGas, MeanFreeTimeSpheres) { check_mean<3>(500, 0.01, 1.5, 2000.0, 11); }

// ---------------------------------------------------------------------------------------------
// 2. Free-time distribution in the Boltzmann limit (phi = 0.002 in 2D, 0.003 in 3D): P(tau > x
// <tau>) from the linear bins, <tau> their mean, within 5% of the collision-weighted mixture <l
// e^(-x l)> at x = 2, 4; at x = 6 the intervals are not one exponential, |P - e^-6| > 3 standard
// errors. The mean is Enskog's (3%).

template <int D>
void check_distribution(int n, double phi, double h, double duration, int blocks) {
  const Observed o = observe_gas<D>(n, phi, h, duration, blocks);
  const MeanResult m = mean_free_time(o);
  const FreeTimeTheory th(D);
  const double tau = m.lin.mean;
  std::printf(
      "[D=%d] phi = %g: %lld intervals, <tau> log bins = %.3f +- %.3f, linear %.3f (Enskog %.3f, "
      "%+.2f%%)\n",
      D, phi, m.count, m.log.mean, m.log.err, tau, o.tau_enskog,
      100.0 * (m.log.mean / o.tau_enskog - 1.0));
  EXPECT_EQ(m.over, 0);
  EXPECT_NEAR(m.log.mean / o.tau_enskog, 1.0, 0.03);
  for (double x : {2.0, 4.0, 6.0}) {
    const Tail t = tail_fraction(o, x * tau);
    const double p = th.interval_tail(x), tol = 0.05 * p;
    std::printf(
        "  x = %g: P(tau > x<tau>) = %.5f +- %.5f vs collision-weighted mixture %.5f (%+.1f%%%s); "
        "exp(-x) = %.5f (%.1f standard errors away%s)\n",
        x, t.p, t.err, p, 100.0 * (t.p / p - 1.0), x < 5.0 ? ", tol 5%" : "", std::exp(-x),
        std::abs(t.p - std::exp(-x)) / t.err, x < 5.0 ? "" : ", need > 3");
    if (x < 5.0) {
      EXPECT_NEAR(t.p, p, tol) << "x = " << x;
    } else {
      EXPECT_GT(std::abs(t.p - std::exp(-x)), 3.0 * t.err);
    }
  }
}

TEST(ObserverGas, FreeTimeDistributionDisks) {
  check_distribution<2>(500, 0.002, 10.0, 150000.0, 11);
}
TEST(ObserverGas, FreeTimeDistributionSpheres) {
  check_distribution<3>(500, 0.003, 3.0, 15000.0, 11);
}

}  // namespace
