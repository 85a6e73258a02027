// CollisionTimes in D = 2 and 3: hand-made hit sequences land in known bins and blocks (exact
// counts), the interval rule, readings A and B, the HDF5 layout, and agreement with a raw record.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

#include "core/prepare.hpp"
#include "helpers.hpp"
#include "io/h5_reader.hpp"
#include "observers/collision_times.hpp"

namespace chute {
namespace {

using Counts = std::vector<std::int64_t>;
const std::string kG = "/observers/collision_times";

// Bins: tau 1e-3 .. 1e3 (60 bins, edge k = 1e-3 10^(k/10)), |J| 1e-3 .. 1e2 (50 bins),
// linear 10 bins on [0, 10]; window [10, 110] in 2 blocks (block 1 from t = 60).
CollisionTimesSpec spec(std::vector<double> cutoffs = {}) {
  CollisionTimesSpec s;
  s.regions = {{"all", {0.0, 10.0}, {0.0, 10.0}}, {"left", {0.0, 5.0}, {0.0, 10.0}}};
  s.tau_min = 1e-3, s.tau_max = 1e3, s.per_decade = 10;
  s.linear_max = 10.0, s.linear_bins = 10;
  s.impulse_min = 1e-3, s.impulse_max = 1e2;
  s.blocks = 2;
  s.cutoffs = std::move(cutoffs);
  return s;
}

template <int D>
CollisionTimes<D> make(const CollisionTimesSpec& s, double t0 = 10.0, double T = 100.0) {
  return CollisionTimes<D>(s, Window<D>{t0, T, test::box_world<D>(Vec<D>::Constant(10.0)), 8});
}

template <int D>
void pair(CollisionTimes<D>& ob, double t, int i, int j, double J, double xi, double yi, double xj,
          double yj) {
  double ri[D], rj[D], q[D] = {};
  ri[0] = xi, ri[1] = yi, rj[0] = xj, rj[1] = yj;
  if constexpr (D == 3) ri[2] = rj[2] = 1.0;
  q[0] = 1.0;
  ob.pair(PairHit{t, i, j, J, q, ri, rj, 1.0, 1.0});
}

template <int D>
void wall(CollisionTimes<D>& ob, double t, int i, int face, double dpx, double dpy, double x,
          double y, bool transmitted = false) {
  double dp[D] = {}, r[D] = {};
  dp[0] = dpx, dp[1] = dpy, r[0] = x, r[1] = y;
  ob.face(FaceHit{t, i, face, transmitted, dp, r});
}

// Writes the observer to a fresh file and reads datasets back.
struct Out {
  std::string file;
  template <int D>
  explicit Out(const CollisionTimes<D>& ob) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    file = (std::filesystem::temp_directory_path() /
            ("chute_ct_" + std::to_string(::getpid()) + "_" + info->name() + ".h5"))
               .string();
    H5Writer w(file);
    ob.write(w, kG);
    w.commit();
  }
  ~Out() { std::filesystem::remove(file); }
  Counts get(const std::string& p, std::vector<hsize_t>* dims = nullptr) const {
    return read_int64s(file, kG + "/" + p, dims);
  }
  std::int64_t total(const std::string& region, const std::string& base) const {
    std::int64_t n = 0;
    for (const char* part : {"_counts", "_underflow", "_overflow"})
      for (std::int64_t c : get(region + "/" + base + part)) n += c;
    return n;
  }
};

// A rows x cols table of zeros but for the listed (row, bin, count).
Counts table(int rows, int cols, std::vector<std::tuple<int, int, int>> hits) {
  Counts c(static_cast<std::size_t>(rows) * cols, 0);
  for (auto [r, k, n] : hits) c[static_cast<std::size_t>(r) * cols + k] += n;
  return c;
}

template <int D>
void pair_bins_and_blocks() {
  CollisionTimes<D> ob = make<D>(spec());
  pair<D>(ob, 5.0, 0, 1, 1.0, 2, 5, 4, 5);       // before t0: nothing
  pair<D>(ob, 20.0, 0, 1, 0.03, 2, 5, 4, 5);     // |J| bin 14; intervals started at 5 < t0
  pair<D>(ob, 20.3, 0, 1, 3.0, 2.3, 5, 4.3, 5);  // tau 0.3 (bin 24) x2, |J| bin 34
  pair<D>(ob, 90.0, 0, 2, 0.3, 7, 5, 9, 5);      // grain 0: tau 69.7 (48), d 4.7 (36); block 1
  pair<D>(ob, 90.0005, 0, 2, 1e-4, 7, 5, 9, 5);  // tau 5e-4 x2: underflow; |J| underflow
  pair<D>(ob, 110.0, 0, 1, 1.2, 1, 5, 3, 5);     // t = t0 + T counts: tau 20.0 (43), 89.7 (49)
  pair<D>(ob, 110.5, 0, 1, 1.2, 1, 5, 3, 5);     // after the window: nothing
  const Out out(ob);
  EXPECT_EQ(out.get("all/tau_log_counts"),
            table(2, 60, {{0, 24, 2}, {1, 48, 1}, {1, 43, 1}, {1, 49, 1}}));
  EXPECT_EQ(out.get("all/tau_log_underflow"), (Counts{0, 2}));
  EXPECT_EQ(out.get("all/tau_log_overflow"), (Counts{0, 0}));
  EXPECT_EQ(out.get("left/tau_log_counts"), table(2, 60, {{0, 24, 2}, {1, 43, 1}, {1, 49, 1}}));
  EXPECT_EQ(out.get("left/tau_log_underflow"), (Counts{0, 0}));
  EXPECT_EQ(out.get("all/tau_lin_counts"), table(2, 10, {{0, 0, 2}, {1, 0, 2}}));
  EXPECT_EQ(out.get("all/tau_lin_overflow"), (Counts{0, 3}));
  EXPECT_EQ(out.get("all/distance_counts"),
            table(2, 60, {{0, 24, 2}, {1, 36, 1}, {1, 37, 1}, {1, 31, 1}}));
  EXPECT_EQ(out.get("all/distance_underflow"), (Counts{0, 2}));
  EXPECT_EQ(out.get("all/impulse_counts"),
            table(2, 50, {{0, 14, 1}, {0, 34, 1}, {1, 24, 1}, {1, 30, 1}}));
  EXPECT_EQ(out.get("all/impulse_underflow"), (Counts{0, 1}));
  EXPECT_EQ(out.get("left/impulse_counts"), table(2, 50, {{0, 14, 1}, {0, 34, 1}, {1, 30, 1}}));
  EXPECT_EQ(out.get("all/tau_impulse_counts"), table(2, 3000,
                                                     {{0, 24 * 50 + 34, 2},
                                                      {1, 48 * 50 + 24, 1},
                                                      {1, 43 * 50 + 30, 1},
                                                      {1, 49 * 50 + 30, 1}}));
  EXPECT_EQ(out.get("all/tau_impulse_outside"), (Counts{0, 2}));
}
TEST(CollisionTimes, PairBinsAndBlocks2D) { pair_bins_and_blocks<2>(); }
TEST(CollisionTimes, PairBinsAndBlocks3D) { pair_bins_and_blocks<3>(); }

template <int D>
void interval_rule() {
  CollisionTimes<D> ob = make<D>(spec({0.5}));
  pair<D>(ob, 9.9, 0, 1, 1.2, 2, 5, 4, 5);   // before t0
  pair<D>(ob, 10.1, 0, 1, 1.2, 2, 5, 4, 5);  // ends an interval that started before t0: no
  pair<D>(ob, 10.4, 0, 1, 1.2, 2, 5, 4, 5);  // started at 10.1 >= t0: tau 0.3 x2 (bin 24)
  pair<D>(ob, 10.0, 2, 3, 1.2, 6, 5, 8, 5);  // exactly at t0: starts intervals
  pair<D>(ob, 10.3, 2, 3, 1.2, 6, 5, 8, 5);  // tau 0.3 x2
  const Out out(ob);
  EXPECT_EQ(out.total("all", "tau_log"), 4);
  EXPECT_EQ(out.get("all/tau_log_counts"), table(2, 60, {{0, 24, 4}}));
  EXPECT_EQ(out.get("all/cutoff_tau_counts"), table(2, 60, {{0, 24, 4}}));
  EXPECT_EQ(out.get("all/impulse_counts"), table(2, 50, {{0, 30, 4}}));
}
TEST(CollisionTimes, IntervalsStartingBeforeT0DoNotCount2D) { interval_rule<2>(); }
TEST(CollisionTimes, IntervalsStartingBeforeT0DoNotCount3D) { interval_rule<3>(); }

// A weak collision between two strong ones: the (tau, |J|) histogram sees two short intervals
// (reading A keeps the one ending in a strong collision); a detector blind below J_c sees one.
template <int D>
void readings_a_and_b() {
  CollisionTimes<D> ob = make<D>(spec({0.1, 2.0}));
  pair<D>(ob, 20.0, 0, 1, 1.5, 2, 5, 4, 5);
  pair<D>(ob, 20.3, 0, 1, 0.015, 2, 5, 4, 5);  // tau 0.3 (24), |J| bin 11
  pair<D>(ob, 21.1, 0, 1, 1.5, 2, 5, 4, 5);    // tau 0.8 (29), |J| bin 31; B: tau 1.1 (30)
  const Out out(ob);
  const Counts tj = out.get("all/tau_impulse_counts");
  EXPECT_EQ(tj, table(2, 3000, {{0, 24 * 50 + 11, 2}, {0, 29 * 50 + 31, 2}}));
  Counts a(60, 0);  // reading A at J_c = 0.1 = impulse edge 20: tau marginal of bins >= 20
  for (int s = 0; s < 60; ++s)
    for (int k = 20; k < 50; ++k) a[s] += tj[s * 50 + k];
  EXPECT_EQ(a, table(1, 60, {{0, 29, 2}}));
  EXPECT_EQ(out.get("all/tau_log_counts"), table(2, 60, {{0, 24, 2}, {0, 29, 2}}));
  std::vector<hsize_t> dims;
  EXPECT_EQ(out.get("all/cutoff_tau_counts", &dims), table(4, 60, {{0, 30, 2}}));  // J_c = 2: none
  EXPECT_EQ(dims, (std::vector<hsize_t>{2, 2, 60}));
}
TEST(CollisionTimes, ReadingsAAndBDiffer2D) { readings_a_and_b<2>(); }
TEST(CollisionTimes, ReadingsAAndBDiffer3D) { readings_a_and_b<3>(); }

template <int D>
void walls_and_sieve() {
  CollisionTimes<D> ob = make<D>(spec({0.1}));
  wall<D>(ob, 30.0, 3, 0, 0.15, 0, 1, 5);  // |J| bin 21
  wall<D>(ob, 30.5, 3, 0, 0.04, 0, 1, 6);  // tau 0.5 (26), |J| bin 16
  wall<D>(ob, 30.7, 3, 0, 0.15, 0, 1, 6);  // tau 0.2 (23); cut-off 0.1: tau 0.7 (28)
  pair<D>(ob, 35.0, 3, 4, 1.0, 1, 5, 3, 5);
  wall<D>(ob, 40.0, 3, 2, 0, 0, 5, 0, true);  // sieve transmission: nothing, ends intervals
  wall<D>(ob, 41.0, 3, 2, 0, 0.15, 6, 1);     // no interval (reset)
  wall<D>(ob, 41.22, 3, 2, 0, 0.15, 6, 1);    // tau 0.22 (23), also above the cut-off
  pair<D>(ob, 45.5, 3, 4, 1.0, 5, 2, 7, 2);   // grain 4: tau 10.5 (40); grain 3: reset
  const Out out(ob);
  EXPECT_EQ(out.get("all/wall_tau_counts"), table(2, 60, {{0, 26, 1}, {0, 23, 2}}));
  EXPECT_EQ(out.get("all/wall_cutoff_tau_counts"), table(2, 60, {{0, 28, 1}, {0, 23, 1}}));
  EXPECT_EQ(out.get("all/wall_impulse_counts"), table(2, 50, {{0, 21, 4}, {0, 16, 1}}));
  EXPECT_EQ(out.get("all/tau_log_counts"), table(2, 60, {{0, 40, 1}}));
  EXPECT_EQ(out.get("all/cutoff_tau_counts"), table(2, 60, {{0, 40, 1}}));
  EXPECT_EQ(out.total("left", "wall_tau"), 2);  // the two ending at x = 1
}
TEST(CollisionTimes, WallHitsAndSieveReset2D) { walls_and_sieve<2>(); }
TEST(CollisionTimes, WallHitsAndSieveReset3D) { walls_and_sieve<3>(); }

TEST(CollisionTimes, LayoutUnitsAndSettings) {
  CollisionTimes<3> ob = make<3>(spec({0.1, 1.0, 3.0}));
  const Out out(ob);
  std::vector<hsize_t> d;
  const std::vector<std::tuple<std::string, std::vector<hsize_t>, std::string>> expect = {
      {"tau_log_edges", {61}, "sqrt(a/g)"},
      {"distance_edges", {61}, "a"},
      {"tau_lin_edges", {11}, "sqrt(a/g)"},
      {"impulse_edges", {51}, "M sqrt(g a)"},
      {"block_edges", {3}, "sqrt(a/g)"},
      {"cutoffs", {3}, "M sqrt(g a)"},
      {"left/tau_log_counts", {2, 60}, "count"},
      {"left/tau_log_underflow", {2}, "count"},
      {"left/tau_lin_counts", {2, 10}, "count"},
      {"left/tau_lin_overflow", {2}, "count"},
      {"left/distance_counts", {2, 60}, "count"},
      {"left/impulse_counts", {2, 50}, "count"},
      {"left/wall_impulse_counts", {2, 50}, "count"},
      {"left/tau_impulse_counts", {2, 60, 50}, "count"},
      {"left/tau_impulse_outside", {2}, "count"},
      {"left/cutoff_tau_counts", {3, 2, 60}, "count"},
      {"left/cutoff_tau_overflow", {3, 2}, "count"},
      {"left/wall_cutoff_tau_counts", {3, 2, 60}, "count"},
      {"left/wall_tau_counts", {2, 60}, "count"},
      {"left/wall_tau_overflow", {2}, "count"}};
  for (const auto& [name, dims, units] : expect) {
    SCOPED_TRACE(name);
    if (units == "count")
      read_int64s(out.file, kG + "/" + name, &d);
    else
      read_doubles(out.file, kG + "/" + name, &d);
    EXPECT_EQ(d, dims);
    EXPECT_EQ(read_attr_string(out.file, kG + "/" + name, "units"), units);
  }
  const std::vector<double> e = read_doubles(out.file, kG + "/tau_log_edges");
  EXPECT_DOUBLE_EQ(e.front(), 1e-3);
  EXPECT_DOUBLE_EQ(e.back(), 1e3);
  EXPECT_DOUBLE_EQ(e[30], 1.0);
  EXPECT_EQ(read_attr_int64(out.file, kG, "per_decade"), 10);
  EXPECT_EQ(read_attr_int64(out.file, kG, "blocks"), 2);
  EXPECT_DOUBLE_EQ(read_attr_double(out.file, kG, "t0"), 10.0);
  EXPECT_DOUBLE_EQ(read_attr_double(out.file, kG, "T"), 100.0);
  EXPECT_EQ(read_attr_doubles(out.file, kG + "/left", "x"), (std::vector<double>{0.0, 5.0}));
  EXPECT_FALSE(read_attr_string(out.file, kG, "interval_rule").empty());
}

TEST(CollisionTimes, RejectsBadSettings) {
  CollisionTimesSpec s = spec();
  s.regions[1].x = {1.0};
  EXPECT_THROW(make<2>(s), InputError);
  s = spec();
  s.regions[1].name = "all";
  EXPECT_THROW(make<2>(s), InputError);
  s = spec();
  s.tau_min = 0.0;
  EXPECT_THROW(make<2>(s), InputError);
}

// Every pair and face hit as the engine reports it.
template <int D>
struct Raw : EventSink {
  struct Hit {
    double t;
    int i, j;  // j = -1 for a wall hit
    double J;
    Vec<D> ri, rj;
  };
  std::vector<Hit> pairs, walls;
  void pair(const PairHit& h) override {
    pairs.push_back(
        {h.t, h.i, h.j, h.impulse, Eigen::Map<const Vec<D>>(h.ri), Eigen::Map<const Vec<D>>(h.rj)});
  }
  void face(const FaceHit& h) override {
    if (h.transmitted) return;
    const Vec<D> r = Eigen::Map<const Vec<D>>(h.r);
    walls.push_back({h.t, h.i, -1, Eigen::Map<const Vec<D>>(h.dp).norm(), r, r});
  }
};

// Intervals of the raw record by the rule, per block: all, and those ending with x <= xh.
struct Tally {
  std::vector<std::int64_t> all, half;
  std::vector<std::int64_t> lin;  // linear bins of the "all" intervals, per block
};

template <int D>
Tally independent(const std::vector<typename Raw<D>::Hit>& hits, int n, double t0, double T,
                  int blocks, double xh, double jc, const CollisionTimesSpec& s) {
  Tally out{std::vector<std::int64_t>(blocks), std::vector<std::int64_t>(blocks),
            std::vector<std::int64_t>(blocks * (s.linear_bins + 1))};
  for (int g = 0; g < n; ++g) {
    double last = -1.0;
    for (const auto& h : hits) {
      if (h.i != g && h.j != g) continue;
      if (!(h.J > jc)) continue;
      const double x = h.i == g ? h.ri[0] : h.rj[0];
      if (last >= t0 && h.t <= t0 + T) {
        const int b = std::min(blocks - 1, static_cast<int>(std::floor((h.t - t0) / T * blocks)));
        ++out.all[b];
        if (x <= xh) ++out.half[b];
        const double tau = h.t - last;
        const int k = tau > s.linear_max
                          ? s.linear_bins
                          : std::min(s.linear_bins - 1,
                                     static_cast<int>(tau * (s.linear_bins / s.linear_max)));
        ++out.lin[b * (s.linear_bins + 1) + k];
      }
      last = h.t;
    }
  }
  return out;
}

// Per-block totals (counts + underflow + overflow) of <region>/<base>, cut-off row c.
std::vector<std::int64_t> totals(const Out& out, const std::string& region, const std::string& base,
                                 int blocks, int c = 0) {
  std::vector<std::int64_t> t(blocks, 0);
  std::vector<hsize_t> d;
  const Counts counts = out.get(region + "/" + base + "_counts", &d);
  const Counts under = out.get(region + "/" + base + "_underflow"),
               over = out.get(region + "/" + base + "_overflow");
  const std::size_t nb = d.back();
  for (int b = 0; b < blocks; ++b) {
    const std::size_t row = static_cast<std::size_t>(c) * blocks + b;
    t[b] = under[row] + over[row];
    for (std::size_t k = 0; k < nb; ++k) t[b] += counts[row * nb + k];
  }
  return t;
}

template <int D>
void engine_consistency(int n, double side) {
  World<D> w = test::box_world<D>(Vec<D>::Constant(side));
  GrainsSpec gs;
  gs.count = n;
  gs.placement = "random";
  const State<D> s0 = prepare_grains<D>(gs, w, "test_collision_times");
  const double t0 = 5.0, T = 40.0, jc = 1.0;
  const int blocks = 4;
  CollisionTimesSpec s;
  s.regions = {{"box", {0.0, side}, {0.0, side}}, {"half", {0.0, side / 2}, {0.0, side}}};
  s.blocks = blocks;
  s.cutoffs = {jc};
  CollisionTimes<D> ob(s, Window<D>{t0, T, w, n});
  Raw<D> raw;
  Engine<D, Mode::free> e(w, s0);
  e.add_sink(&ob, true, true);
  e.add_sink(&raw, true, true);
  e.run_until(t0 + T + 5.0);
  const Out out(ob);
  const Tally tau = independent<D>(raw.pairs, n, t0, T, blocks, side / 2, -1.0, s);
  const Tally cut = independent<D>(raw.pairs, n, t0, T, blocks, side / 2, jc, s);
  const Tally wt = independent<D>(raw.walls, n, t0, T, blocks, side / 2, -1.0, s);
  std::vector<std::int64_t> imp(blocks), imp_half(blocks), wall_imp(blocks);
  for (const auto* list : {&raw.pairs, &raw.walls})
    for (const auto& h : *list)
      if (h.t >= t0 && h.t <= t0 + T) {
        const int b = std::min(blocks - 1, static_cast<int>(std::floor((h.t - t0) / T * blocks)));
        if (h.j < 0)
          ++wall_imp[b];
        else
          ++imp[b];
        if (h.j >= 0 && 0.5 * (h.ri[0] + h.rj[0]) <= side / 2) ++imp_half[b];
      }
  EXPECT_EQ(totals(out, "box", "tau_log", blocks), tau.all);
  EXPECT_EQ(totals(out, "half", "tau_log", blocks), tau.half);
  EXPECT_EQ(totals(out, "box", "distance", blocks), tau.all);
  Counts lin = out.get("box/tau_lin_counts"), lin_over = out.get("box/tau_lin_overflow"), lin_ref;
  for (int b = 0; b < blocks; ++b) {
    lin_ref.insert(lin_ref.end(), tau.lin.begin() + b * (s.linear_bins + 1),
                   tau.lin.begin() + (b + 1) * (s.linear_bins + 1) - 1);
    EXPECT_EQ(lin_over[b], tau.lin[(b + 1) * (s.linear_bins + 1) - 1]);
  }
  EXPECT_EQ(lin, lin_ref);
  EXPECT_EQ(totals(out, "box", "impulse", blocks), imp);
  EXPECT_EQ(totals(out, "half", "impulse", blocks), imp_half);
  EXPECT_EQ(totals(out, "box", "cutoff_tau", blocks), cut.all);
  EXPECT_EQ(totals(out, "half", "cutoff_tau", blocks), cut.half);
  EXPECT_EQ(totals(out, "box", "wall_tau", blocks), wt.all);
  EXPECT_EQ(totals(out, "box", "wall_impulse", blocks), wall_imp);
  std::int64_t n_tau = 0, n_cut = 0, n_imp = 0, n_wall = 0, n_2d = 0;
  for (int b = 0; b < blocks; ++b)
    n_tau += tau.all[b], n_cut += cut.all[b], n_imp += imp[b], n_wall += wt.all[b];
  for (std::int64_t c : out.get("box/tau_impulse_counts")) n_2d += c;
  for (std::int64_t c : out.get("box/tau_impulse_outside")) n_2d += c;
  EXPECT_EQ(n_2d, n_tau);
  std::printf(
      "[D=%d] %d grains, %zu pair hits recorded, %lld in the window; intervals %lld, "
      "|J| > %g intervals %lld, wall intervals %lld (compared per block)\n",
      D, n, raw.pairs.size(), static_cast<long long>(n_imp), static_cast<long long>(n_tau), jc,
      static_cast<long long>(n_cut), static_cast<long long>(n_wall));
  EXPECT_GT(n_tau, 1000);
  EXPECT_GT(n_cut, 0);
  EXPECT_LT(n_cut, n_tau);
  EXPECT_GT(n_wall, 100);
}
TEST(CollisionTimesEngine, HistogramTotalsMatchRawRecord2D) { engine_consistency<2>(100, 40.0); }
TEST(CollisionTimesEngine, HistogramTotalsMatchRawRecord3D) { engine_consistency<3>(100, 15.0); }

}  // namespace
}  // namespace chute
