// Known answers for the profiles and width observers: lattice phi = pi/4, pi/6; caps int pi (R^2 -
// z^2) dz; ideal gas P_aa = n kT; one pair hit f r_ij,a J_i,b / (V T); hydrostatics dP_yy/dy = -n m
// g (engine).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "core/engine.hpp"
#include "core/prepare.hpp"
#include "core/rng.hpp"
#include "helpers.hpp"
#include "io/h5_reader.hpp"
#include "observers/profiles.hpp"
#include "observers/width.hpp"

using namespace chute;
using chute::test::box_world;
using chute::test::Grains;

namespace {

constexpr double kPi = 3.14159265358979323846;

template <int D>
Window<D> window(const World<D>& w, double t0 = 0.0, double T = 1.0) {
  return Window<D>{t0, T, w, 0};
}

template <int D>
double slab_volume(const World<D>& w, double dy) {
  return w.L.prod() / w.L[1] * dy;
}

// Volume of a grain of radius R between heights z1 < z2 relative to its centre, from the
// antiderivatives of the cross-section: pi (R^2 z - z^3/3) (3D), z sqrt(R^2 - z^2) + R^2 asin(z/R)
// (2D).
template <int D>
double between(double z1, double z2, double R) {
  auto F = [R](double z) {
    z = std::clamp(z, -R, R);
    if constexpr (D == 3)
      return kPi * (R * R * z - z * z * z / 3.0);
    else
      return z * std::sqrt(R * R - z * z) + R * R * std::asin(z / R);
  };
  return F(z2) - F(z1);
}

// A simple-cubic (square) lattice of touching unit grains, spacing 2, starting at y0 + 1.
template <int D>
void lattice(double dy, bool periodic_y, double y0) {
  Vec<D> L = Vec<D>::Constant(8.0);
  L[1] = 24.0;
  std::vector<bool> per(D, false);
  per[1] = periodic_y;
  const World<D> w = box_world<D>(L, per);
  Grains<D> g;
  for (int k = 0; k < (D == 3 ? 4 * 12 * 4 : 4 * 12); ++k) {
    Vec<D> r;
    r[0] = 1.0 + 2.0 * (k % 4);
    r[1] = std::fmod(y0 + 1.0 + 2.0 * ((k / 4) % 12), L[1]);
    if constexpr (D == 3) r[2] = 1.0 + 2.0 * (k / 48);
    g.add(r, Vec<D>::Zero(), 1.0);
  }
  Profiles<D> ob(ProfilesSpec{dy, 0.1}, window(w));
  ob.sample(0.1, g.s);
  ob.sample(0.2, g.s);
  const ProfilesResult r = ob.result();
  const double exact = D == 3 ? kPi / 6.0 : kPi / 4.0;
  double worst = 0.0;
  for (int k = 0; k < r.nslab; ++k) worst = std::max(worst, std::abs(r.phi[k] - exact));
  std::printf(
      "[D=%d] lattice dy = %g, periodic y = %d, offset %g: %d slabs, max |phi - exact| = %.2e\n", D,
      dy, periodic_y, y0, r.nslab, worst);
  EXPECT_LT(worst, 1e-12);
  for (int k = 0; k < r.nslab; ++k) {
    EXPECT_EQ(r.pressure_kinetic[(k * D + 1) * D + 1], 0.0);
    EXPECT_EQ(r.velocity[k * D + 1], 0.0);
  }
}

TEST(ProfilesPacking, Lattice2D) {
  lattice<2>(2.0, false, 0.0);
  lattice<2>(4.0, false, 0.0);
  lattice<2>(2.0, true, 0.7);
  lattice<2>(6.0, true, 0.7);
}
TEST(ProfilesPacking, Lattice3D) {
  lattice<3>(2.0, false, 0.0);
  lattice<3>(4.0, false, 0.0);
  lattice<3>(2.0, true, 0.7);
  lattice<3>(6.0, true, 0.7);
}

// One grain (R = 1.5 at y = 5.3, v = (0.3, -2)) over slabs of 1 and a heavy one inside slab 4: caps
// in slabs 3 .. 6, and mass-weighted velocities m w v / m w.
template <int D>
void caps() {
  Vec<D> L = Vec<D>::Constant(10.0);
  const World<D> w = box_world<D>(L);
  Vec<D> r = Vec<D>::Constant(5.0), v = Vec<D>::Zero(), r2 = r, v2 = v;
  r[1] = 5.3;
  v[0] = 0.3;
  v[1] = -2.0;
  r2[1] = 4.5;
  r2[0] = 2.0;
  v2[1] = 1.0;
  Grains<D> g;
  g.add(r, v, 1.5, 1.0).add(r2, v2, 0.25, 3.0);
  Profiles<D> ob(ProfilesSpec{1.0, 0.1}, window(w));
  ob.sample(0.1, g.s);
  const ProfilesResult res = ob.result();
  const double V1 = slab_volume(w, 1.0), Vg = grain_volume<D>(1.5), Vs = grain_volume<D>(0.25);
  for (int k = 0; k < res.nslab; ++k) {
    const double vol = between<D>(k - 5.3, k + 1 - 5.3, 1.5);
    const double small = k == 4 ? Vs : 0.0;
    EXPECT_NEAR(res.phi[k] * V1, vol + small, 1e-12) << "slab " << k;
    if (vol > 0.0 && k != 4) {
      EXPECT_NEAR(res.velocity[k * D + 1], -2.0, 1e-12);
    }
    if (k == 4) {
      const double mw = vol / Vg;
      EXPECT_NEAR(res.velocity[k * D + 1], (-2.0 * mw + 3.0) / (mw + 3.0), 1e-12);
      EXPECT_NEAR(res.velocity[k * D + 0], 0.3 * mw / (mw + 3.0), 1e-12);
    }
  }
  if constexpr (D == 3) {  // the cap above y = 6: h = 0.8, pi h^2 (3R - h)/3
    EXPECT_NEAR(res.phi[6] * V1, kPi * 0.64 * (4.5 - 0.8) / 3.0, 1e-12);
  }
  std::printf("[D=%d] caps: phi of slabs 3..6 = %.6f %.6f %.6f %.6f (grain R = 1.5 at y = 5.3)\n",
              D, res.phi[3], res.phi[4], res.phi[5], res.phi[6]);
}
TEST(ProfilesPacking, Caps2D) { caps<2>(); }
TEST(ProfilesPacking, Caps3D) { caps<3>(); }

// Ideal gas in a periodic box: small grains (R = 0.05, w ~ 1) at uniform positions, Maxwellian
// velocities at kT = 1.7, a fresh state per sample; P_aa = n kT, SE(P_xy) = kT sqrt(n/(V_slab
// N_s)), kurtosis 3.
template <int D>
void ideal_gas(int n, int ns) {
  Vec<D> L = Vec<D>::Constant(10.0);
  L[1] = 20.0;
  const World<D> w = box_world<D>(L, std::vector<bool>(D, true));
  const double kT = 1.7, nd = n / L.prod();
  Profiles<D> ob(ProfilesSpec{2.0, 0.1}, window(w));
  Grains<D> g;
  for (int i = 0; i < n; ++i) g.add(Vec<D>::Zero(), Vec<D>::Zero(), 0.05, 1.0);
  for (int s = 0; s < ns; ++s) {
    for (int i = 0; i < n; ++i)
      for (int a = 0; a < D; ++a) {
        const std::uint64_t c = static_cast<std::uint64_t>(s) * D + a;
        g.s.r[i][a] = L[a] * uniform(7, Stream::position, i, c);
        g.s.v[i][a] = std::sqrt(kT) * normal(7, Stream::velocity, i, c);
      }
    ob.sample(0.1 * (s + 1), g.s);
  }
  const ProfilesResult r = ob.result();
  const double se = kT * std::sqrt(nd / (slab_volume(w, 2.0) * ns));
  double worst_diag = 0.0, worst_xy = 0.0, worst_kurt = 0.0;
  for (int k = 0; k < r.nslab; ++k) {
    for (int a = 0; a < D; ++a)
      worst_diag =
          std::max(worst_diag, std::abs(r.pressure[k * D * D + a * D + a] / (nd * kT) - 1.0));
    worst_xy = std::max(worst_xy, std::abs(r.pressure[k * D * D + 1]) / se);
    worst_kurt = std::max(worst_kurt, std::abs(r.kurtosis_vy[k] / 3.0 - 1.0));
    EXPECT_EQ(r.pressure_collisional[k * D * D], 0.0);
  }
  std::printf(
      "[D=%d] ideal gas, %d grains x %d samples: max |P_aa/(n kT) - 1| = %.4f (tol 0.02), "
      "max |P_xy|/SE = %.2f (tol 3), max |kurtosis/3 - 1| = %.4f\n",
      D, n, ns, worst_diag, worst_xy, worst_kurt);
  EXPECT_LT(worst_diag, 0.02);
  EXPECT_LT(worst_xy, 3.0);
  EXPECT_LT(worst_kurt, 0.05);
}
TEST(ProfilesIdealGas, Disks) { ideal_gas<2>(2500, 500); }
TEST(ProfilesIdealGas, Spheres) { ideal_gas<3>(2500, 500); }

// One pair hit: q = (0.6, 0.8), |r_ij| = 2, impulse 0.7: r_ij,a J_i,b = 1.4 q_a q_b, the segment
// y = 3.5 .. 5.1 split 0.5 : 1 : 0.1 over slabs 3, 4, 5; a hit outside [t0, t0 + T] counts for
// nothing.
template <int D>
void one_hit() {
  const World<D> w = box_world<D>(Vec<D>::Constant(10.0));
  const double T = 4.0;
  Profiles<D> ob(ProfilesSpec{1.0, 0.1}, window(w, 10.0, T));
  WidthProfiles<D> wp(WidthSpec{{4.0, 8.0}, 1.0, 1.0, 0.1}, window(w, 10.0, T));
  double q[D] = {}, ri[D], rj[D];
  q[0] = 0.6;
  q[1] = 0.8;
  for (int a = 0; a < D; ++a) ri[a] = rj[a] = 5.0;
  ri[0] = 2.5;
  ri[1] = 3.5;
  for (int a = 0; a < D; ++a) rj[a] = ri[a] + 2.0 * q[a];
  for (double t : {11.0, 9.0, 14.5}) {
    const PairHit h{t, 0, 1, 0.7, q, ri, rj, 1.0, 1.0};
    ob.pair(h);
    wp.pair(h);
  }
  const ProfilesResult r = ob.result();
  const double V = slab_volume(w, 1.0), frac[] = {0.5 / 1.6, 1.0 / 1.6, 0.1 / 1.6};
  for (int k = 0; k < r.nslab; ++k)
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) {
        const double f = k >= 3 && k <= 5 ? frac[k - 3] : 0.0;
        EXPECT_NEAR(r.pressure_collisional[(k * D + a) * D + b] * V * T, f * 1.4 * q[a] * q[b],
                    1e-12);
      }
  // Width: midpoint y = 4.3 in the window around 4 only; x = 2.5 .. 3.7 split 0.5 : 0.7 over bins
  // 2, 3.
  const WidthResult wr = wp.result();
  const double Vb = 2.0 * (D == 3 ? 10.0 : 1.0);
  for (int k = 0; k < wr.nx; ++k) {
    const double f = k == 2 ? 0.5 / 1.2 : k == 3 ? 0.7 / 1.2 : 0.0;
    EXPECT_NEAR(wr.pxy_collisional[k] * Vb * T, f * 1.4 * 0.48, 1e-12) << "bin " << k;
    EXPECT_EQ(wr.pxy_collisional[wr.nx + k], 0.0);
  }
  std::printf(
      "[D=%d] one hit: P_yy,coll V T in slabs 3, 4, 5 = %.6f %.6f %.6f (expect 0.28 0.56 0.056)\n",
      D, r.pressure_collisional[(3 * D + 1) * D + 1] * V * T,
      r.pressure_collisional[(4 * D + 1) * D + 1] * V * T,
      r.pressure_collisional[(5 * D + 1) * D + 1] * V * T);
}
TEST(ProfilesCollisional, OneHit2D) { one_hit<2>(); }
TEST(ProfilesCollisional, OneHit3D) { one_hit<3>(); }

// Elastic gas under gravity in a closed box (real engine): a line fitted to P_yy (kinetic +
// collisional) over the bulk has slope -m g <n> over the same slabs, n = phi / v_grain.
template <int D>
void hydrostatic(int n, const Vec<D>& L, double g, double warmup, double duration) {
  World<D> w = box_world<D>(L);
  w.g = g;
  w.seed = 17;
  GrainsSpec gs;
  gs.count = n;
  const State<D> s0 = prepare_grains<D>(gs, w, "test_profiles");
  Engine<D, Mode::gravity> e(w, s0);
  e.run_until(warmup);
  Profiles<D> ob(ProfilesSpec{2.0, 1.0}, Window<D>{warmup, duration, w, n});
  e.add_sink(&ob, true, false);
  for (double t : ob.sample_times()) {
    e.run_until(t);
    ob.sample(t, e.state());
  }
  e.run_until(warmup + duration);
  const ProfilesResult r = ob.result();
  double sw = 0, sy = 0, sp = 0, syy = 0, syp = 0, sn = 0, coll = 0, kin = 0;
  for (int k = 0; k < r.nslab; ++k) {
    if (r.y[k] < 6.0 || r.y[k] > L[1] - 6.0) continue;
    const double p = r.pressure[(k * D + 1) * D + 1];
    sw += 1;
    sy += r.y[k];
    sp += p;
    syy += r.y[k] * r.y[k];
    syp += r.y[k] * p;
    sn += r.phi[k] / grain_volume<D>(1.0);
    coll += r.pressure_collisional[(k * D + 1) * D + 1];
    kin += r.pressure_kinetic[(k * D + 1) * D + 1];
  }
  const double slope = (sw * syp - sy * sp) / (sw * syy - sy * sy), expected = -g * sn / sw;
  std::printf(
      "[D=%d] hydrostatics, %d grains, %lld collisions, %d bulk slabs: dP_yy/dy = %.5g vs -n m g = "
      "%.5g "
      "(%+.2f%%, tol 10%%); collisional/kinetic P_yy = %.3f\n",
      D, n, e.counters.collisions, static_cast<int>(sw), slope, expected,
      100.0 * (slope / expected - 1.0), coll / kin);
  EXPECT_NEAR(slope / expected, 1.0, 0.10);
}
TEST(ProfilesHydrostatic, Disks) { hydrostatic<2>(250, Vec<2>(100.0, 40.0), 0.05, 300.0, 3000.0); }
TEST(ProfilesHydrostatic, Spheres) {
  hydrostatic<3>(200, Vec<3>(12.0, 40.0, 12.0), 0.05, 300.0, 2000.0);
}

// Width observer on a hand-made state: centre-based windows |y - h| <= 2, mass-weighted v_y per
// bin.
template <int D>
void width_state() {
  Vec<D> L = Vec<D>::Constant(10.0);
  L[1] = 20.0;
  const World<D> w = box_world<D>(L);
  Grains<D> g;
  auto add = [&g](double x, double y, double vy, double m) {
    Vec<D> r = Vec<D>::Constant(5.0), v = Vec<D>::Zero();
    r[0] = x;
    r[1] = y;
    v[1] = vy;
    g.add(r, v, 0.5, m);
  };
  add(2.5, 4.0, -1.0, 1.0);
  add(2.7, 6.5, -3.0, 2.0);
  add(2.2, 7.5, 9.0, 1.0);  // |y - 5| > 2: in no window
  add(7.2, 14.0, 0.5, 1.0);
  add(9.9, 13.0, -0.25, 1.0);
  WidthProfiles<D> wp(WidthSpec{{5.0, 15.0}, 2.0, 1.0, 0.1}, window(w));
  wp.sample(0.1, g.s);
  wp.sample(0.2, g.s);
  const WidthResult r = wp.result();
  const double Vb = 4.0 * (D == 3 ? 10.0 : 1.0);
  EXPECT_NEAR(r.vy[2], -7.0 / 3.0, 1e-12);
  EXPECT_NEAR(r.fluctuation_vy[2], 8.0 / 9.0, 1e-12);
  EXPECT_NEAR(r.number_density[2], 2.0 / Vb, 1e-12);
  EXPECT_NEAR(r.vy[r.nx + 7], 0.5, 1e-12);
  EXPECT_NEAR(r.vy[r.nx + 9], -0.25, 1e-12);
  EXPECT_EQ(r.samples[2], 4);
  for (int k = 0; k < r.nx; ++k) {
    EXPECT_EQ(std::isnan(r.vy[k]), k != 2) << k;
    EXPECT_EQ(std::isnan(r.vy[r.nx + k]), k != 7 && k != 9) << k;
    EXPECT_NEAR(r.x[k], k + 0.5, 1e-12);
  }
  std::printf(
      "[D=%d] width: v_y(bin 2, h = 5) = %.6f (expect -7/3), dv_y^2 = %.6f (8/9), "
      "v_y(bins 7, 9, h = 15) = %.3f %.3f\n",
      D, r.vy[2], r.fluctuation_vy[2], r.vy[r.nx + 7], r.vy[r.nx + 9]);
}
TEST(WidthProfiles, HandMadeState2D) { width_state<2>(); }
TEST(WidthProfiles, HandMadeState3D) { width_state<3>(); }

// Both observers write every dataset with its units and the settings as attributes.
TEST(ProfilesWrite, DatasetsAndUnits) {
  const World<3> w = box_world<3>(Vec<3>(6.0, 10.0, 6.0));
  Grains<3> g;
  g.add(Vec<3>(3.0, 5.0, 3.0), Vec<3>(0.1, -1.0, 0.0), 1.0);
  Profiles<3> p(ProfilesSpec{2.0, 0.5}, window(w, 0.0, 1.0));
  WidthProfiles<3> x(WidthSpec{{5.0}, 2.0, 1.0, 0.5}, window(w, 0.0, 1.0));
  for (double t : p.sample_times()) {
    p.sample(t, g.s);
    x.sample(t, g.s);
  }
  const auto dir =
      std::filesystem::temp_directory_path() / ("chute_profiles_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "obs.h5").string();
  H5Writer out(file);
  p.write(out, "/observers/profiles");
  x.write(out, "/observers/width");
  out.commit();
  std::vector<hsize_t> dims;
  read_doubles(file, "/observers/profiles/pressure", &dims);
  EXPECT_EQ(dims, (std::vector<hsize_t>{5, 3, 3}));
  EXPECT_EQ(read_attr_string(file, "/observers/profiles/pressure", "units"), "M g / a^2");
  EXPECT_EQ(read_attr_string(file, "/observers/profiles/acceleration_y", "units"), "g");
  EXPECT_EQ(read_attr_int64(file, "/observers/profiles", "n_samples"), 2);
  read_doubles(file, "/observers/width/pxy", &dims);
  EXPECT_EQ(dims, (std::vector<hsize_t>{1, 6}));
  EXPECT_EQ(read_attr_double(file, "/observers/width", "half_height"), 2.0);
  for (const char* d :
       {"profiles/y", "profiles/phi", "profiles/velocity", "profiles/fluctuation",
        "profiles/kurtosis_vy", "profiles/pressure_kinetic", "profiles/pressure_collisional",
        "profiles/samples", "width/x", "width/heights", "width/vy", "width/fluctuation_vy",
        "width/number_density", "width/pxy_kinetic", "width/pxy_collisional", "width/samples"})
    EXPECT_TRUE(has_attr(file, std::string("/observers/") + d, "units")) << d;
  std::filesystem::remove_all(dir);
}

}  // namespace
