// Profiles in time blocks ([observe.profiles] block): a rigid lattice in free fall has phi = pi/4
// (pi/6) in every block and v_y,j = -g <t>_j; on a chute, the N_j-weighted block means of phi
// and the (N_j M_j)-weighted ones of v_y are the whole-window profiles; without `block` the file
// holds no blocks; a negative, non-number or too short block is refused (exit 2, the key named).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "cli.hpp"
#include "helpers.hpp"
#include "io/h5_reader.hpp"
#include "observers/profiles.hpp"

namespace chute {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Touching unit grains on a square (cubic) lattice of spacing 2 in a box periodic along y, all
// with y(t) = y0 - g t^2 / 2, v_y = -g t: with slabs of dy = 2 every slab holds the same grain
// mass at every sample, so block j has phi_j = pi/4 (2D), pi/6 (3D) and v_y,j = -g (mean of its
// sampling times) = -g (t0 + every (k_first + k_last) / 2), samples k = k_first .. k_last.
template <int D>
void free_fall() {
  Vec<D> L = Vec<D>::Constant(8.0);
  L[1] = 24.0;
  std::vector<bool> per(D, false);
  per[1] = true;
  const World<D> w = test::box_world<D>(L, per);
  const double g = 0.8, t0 = 1.0, T = 5.0, every = 0.25, block = 1.5;
  test::Grains<D> lattice;
  const int n = D == 3 ? 4 * 12 * 4 : 4 * 12;
  for (int k = 0; k < n; ++k) {
    Vec<D> r;
    r[0] = 1.0 + 2.0 * (k % 4);
    r[1] = 1.3 + 2.0 * ((k / 4) % 12);
    if constexpr (D == 3) r[2] = 1.0 + 2.0 * (k / 48);
    lattice.add(r, Vec<D>::Zero(), 1.0);
  }
  Profiles<D> ob(ProfilesSpec{2.0, every, block}, Window<D>{t0, T, w, n});
  for (double t : ob.sample_times()) {
    State<D> s = lattice.s;
    for (int i = 0; i < n; ++i) {
      s.r[i][1] = std::fmod(lattice.s.r[i][1] - 0.5 * g * t * t + 100.0 * L[1], L[1]);
      s.v[i][1] = -g * t;
    }
    ob.sample(t, s);
  }
  const ProfileBlocksResult r = *ob.blocks_result();
  ASSERT_EQ(r.nblock, 4);  // 20 samples: 6, 6, 6 and the last 2
  EXPECT_EQ(r.n_samples, (std::vector<std::int64_t>{6, 6, 6, 2}));
  const double phi = D == 3 ? kPi / 6.0 : kPi / 4.0;
  double worst_phi = 0.0, worst_vy = 0.0;
  for (int j = 0; j < r.nblock; ++j) {
    EXPECT_DOUBLE_EQ(r.t[j], t0 + j * block);
    const int first = 6 * j + 1, last = std::min(6 * j + 6, 20);
    const double vy = -g * (t0 + every * 0.5 * (first + last));
    for (int k = 0; k < r.nslab; ++k) {
      const std::size_t i = static_cast<std::size_t>(j) * r.nslab + k;
      worst_phi = std::max(worst_phi, std::abs(r.phi[i] / phi - 1.0));
      worst_vy = std::max(worst_vy, std::abs(r.vy[i] / vy - 1.0));
    }
  }
  std::printf(
      "[D=%d] free-falling lattice, %d blocks x %d slabs: max relative error phi %.2e, v_y %.2e "
      "(v_y,3 = %.6f, expect %.6f)\n",
      D, r.nblock, r.nslab, worst_phi, worst_vy, r.vy[3 * r.nslab], -g * (t0 + every * 19.5));
  EXPECT_LT(worst_phi, 1e-12);
  EXPECT_LT(worst_vy, 1e-12);
}
TEST(ProfileBlocks, FreeFallingLattice2D) { free_fall<2>(); }
TEST(ProfileBlocks, FreeFallingLattice3D) { free_fall<3>(); }

class ProfileBlocksCli : public Cli {
 protected:
  // A short chute with slab profiles every 0.1, blocks of `block` (none when empty), into out.h5.
  void run_chute(int d, const std::string& block) const {
    std::string args = "run " + copy_scene(chute_scene(d)) + " -o out.h5 --quiet" +
                       " --set run.warmup=2 --set run.duration=6 --set observe.profiles.every=0.1";
    if (!block.empty()) args += " --set observe.profiles.block=" + block;
    const Result r = chute(args);
    ASSERT_EQ(r.status, 0) << r.err;
  }
  std::vector<double> doubles(const std::string& name, std::vector<hsize_t>* dims = nullptr) const {
    return read_doubles(path("out.h5"), "/observers/profiles/" + name, dims);
  }
  void invariant(int d) const;
};

// The invariant, on a flowing chute (6 time units, blocks of 0.7: 8 of 7 samples and one of 4):
// sum_j N_j phi_j / N = phi and sum_j N_j M_j v_y,j / sum_j N_j M_j = u_y to 1e-12 of phi and of
// |u_y| + sqrt(<dv_y^2>).
void ProfileBlocksCli::invariant(int d) const {
  std::vector<hsize_t> dims;
  const std::vector<double> phi_b = doubles("blocks/phi", &dims), vy_b = doubles("blocks/vy"),
                            mass_b = doubles("blocks/mass"), phi = doubles("phi"),
                            u = doubles("velocity"), dv2 = doubles("fluctuation");
  const std::vector<std::int64_t> N =
      read_int64s(path("out.h5"), "/observers/profiles/blocks/n_samples");
  const std::string file = path("out.h5");
  ASSERT_EQ(dims.size(), 2u);
  const std::size_t nb = dims[0], ns = dims[1];
  ASSERT_EQ(nb, 9u);
  ASSERT_EQ(ns, phi.size());
  EXPECT_EQ(N, (std::vector<std::int64_t>{7, 7, 7, 7, 7, 7, 7, 7, 4}));
  EXPECT_EQ(read_attr_double(file, "/observers/profiles", "block"), 0.7);
  double worst_phi = 0.0, worst_vy = 0.0, vy_range = 0.0;
  int compared = 0;
  for (std::size_t k = 0; k < ns; ++k) {
    double sp = 0.0, sn = 0.0, sm = 0.0, smv = 0.0, lo = 1e300, hi = -1e300;
    for (std::size_t j = 0; j < nb; ++j) {
      const double n = static_cast<double>(N[j]), m = mass_b[j * ns + k];
      sp += n * phi_b[j * ns + k];
      sn += n;
      if (m > 0.0) {
        sm += n * m;
        smv += n * m * vy_b[j * ns + k];
        lo = std::min(lo, vy_b[j * ns + k]);
        hi = std::max(hi, vy_b[j * ns + k]);
      }
    }
    const double p = phi[k], uy = u[k * d + 1];
    worst_phi = std::max(worst_phi, p > 0.0 ? std::abs(sp / sn - p) / p : std::abs(sp));
    if (sm > 0.0) {
      worst_vy =
          std::max(worst_vy, std::abs(smv / sm - uy) / (std::abs(uy) + std::sqrt(dv2[k * d + 1])));
      vy_range = std::max(vy_range, hi - lo);
      ++compared;
    } else {
      EXPECT_TRUE(std::isnan(uy)) << "slab " << k;
    }
  }
  std::printf(
      "[D=%d] chute, %zu blocks x %zu slabs: block means vs whole window: phi %.2e, v_y %.2e "
      "(relative; %d slabs with grains, largest spread of v_y over the blocks %.3f)\n",
      d, nb, ns, worst_phi, worst_vy, compared, vy_range);
  EXPECT_LT(worst_phi, 1e-12);
  EXPECT_LT(worst_vy, 1e-12);
  EXPECT_GT(compared, 0);
  EXPECT_GT(vy_range, 0.1);  // the blocks differ: the invariant is not met by identical rows
}
TEST_F(ProfileBlocksCli, BlockMeansAreTheWholeWindow2D) {
  run_chute(2, "0.7");
  invariant(2);
}
TEST_F(ProfileBlocksCli, BlockMeansAreTheWholeWindow3D) {
  run_chute(3, "0.7");
  invariant(3);
}

// Without `block` (or with block = 0) nothing of the blocks is written, nor in the resolved scene.
TEST_F(ProfileBlocksCli, NoBlockWritesNoBlocks) {
  for (const auto& [d, block] : {std::pair{2, ""}, std::pair{3, ""}, std::pair{2, "0"}}) {
    run_chute(d, block);
    const std::string file = path("out.h5");
    EXPECT_TRUE(has_object(file, "/observers/profiles/phi"));
    EXPECT_FALSE(has_object(file, "/observers/profiles/blocks")) << block;
    EXPECT_FALSE(has_attr(file, "/observers/profiles", "block")) << block;
    EXPECT_EQ(read_attr_string(file, "/", "scene").find("block ="), std::string::npos) << block;
  }
}

// A negative, non-number or shorter-than-every block is refused with exit 2, naming file, line
// and key; nothing is written.
TEST_F(ProfileBlocksCli, BadBlockIsRefused) {
  const std::string head =
      "dimension = 2\n[box]\nsize = [20.0, 40.0]\n[grains]\ncount = 10\n[observe.profiles]\n"
      "every = 0.5\n";
  const std::vector<std::pair<std::string, std::string>> cases{
      {"block = -1", "scene.toml:8: key 'observe.profiles.block': must be >= 0, got -1"},
      {"block = \"long\"",
       "scene.toml:8: key 'observe.profiles.block': must be a number, got \"long\""},
      {"block = 0.2",
       "scene.toml:8: key 'observe.profiles.block': must be 0 or >= every = 0.5, got 0.2"}};
  for (const auto& [line, message] : cases) {
    write("scene.toml", head + line + "\n");
    for (const char* command : {"run scene.toml -o out.h5 --quiet", "check scene.toml"}) {
      const Result r = chute(command);
      EXPECT_EQ(r.status, 2) << line;
      EXPECT_EQ(r.err.rfind("chute: " + message, 0), 0u) << r.err;
      EXPECT_EQ(files(), std::set<std::string>{"scene.toml"});
    }
  }
}

}  // namespace
}  // namespace chute
