// Tests for Neighbours<D> (D = 2, 3; periodic, walled, mixed boxes): lists after rebuild_all() and
// after moves + rebuild(i) equal brute-force O(N^2) cube-distance lists, symmetric; image().
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <type_traits>
#include <vector>

#include "core/neighbours.hpp"

using namespace chute;

namespace {

template <int D>
struct Box {
  Vec<D> L, inv_period;
};

template <int D>
struct Setup {
  Box<D> box;
  double h, pad_lo, pad_hi;
  int n;
};

// Minimum image by brute force: the shift k L (|k| <= 10) of smallest |d + k L| per periodic axis.
template <int D>
Vec<D> min_image_brute(const Box<D>& b, Vec<D> d) {
  for (int a = 0; a < D; ++a) {
    if (b.inv_period[a] == 0.0) continue;
    double best = d[a];
    for (int k = -10; k <= 10; ++k)
      if (std::fabs(d[a] + k * b.L[a]) < std::fabs(best)) best = d[a] + k * b.L[a];
    d[a] = best;
  }
  return d;
}

// Euclidean distance between the cubes |x - r0|_inf <= h of two centres in the box (so the
// nearest image is among the shifts -L, 0, L).
template <int D>
double cube_distance(const Box<D>& b, const Vec<D>& ri, const Vec<D>& rj, double h) {
  Vec<D> d = rj - ri;
  for (int a = 0; a < D; ++a)
    if (b.inv_period[a] != 0.0)
      for (double shift : {-b.L[a], b.L[a]})
        if (std::fabs(d[a] + shift) < std::fabs(d[a])) d[a] += shift;
  double s2 = 0.0;
  for (int a = 0; a < D; ++a) {
    const double gap = std::max(0.0, std::fabs(d[a]) - 2.0 * h);
    s2 += gap * gap;
  }
  return std::sqrt(s2);
}

template <int D>
class Grid {
 public:
  Grid(const Setup<D>& s, unsigned seed) : s_(s), gen_(seed), r_(s.n), pad_(s.n) {
    nb_.setup(s.box.L, s.box.inv_period, s.h, s.pad_hi, s.n);
    for (int i = 0; i < s.n; ++i) {
      r_[i] = random_point();
      pad_[i] = random_pad();
      nb_.place(i, r_[i], pad_[i]);
    }
    nb_.rebuild_all(s.n);
  }

  Vec<D> random_point() {
    std::uniform_real_distribution<double> U(0.0, 1.0);
    Vec<D> r;
    for (int a = 0; a < D; ++a) r[a] = U(gen_) * s_.box.L[a];
    return r;
  }
  double random_pad() { return std::uniform_real_distribution<double>(s_.pad_lo, s_.pad_hi)(gen_); }

  // Move grain i: a jump anywhere, a small step (wrapped on periodic axes), or onto an edge.
  void move(int i) {
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    const double kind = 0.5 * (U(gen_) + 1.0);
    Vec<D> r = r_[i];
    if (kind < 0.3) {
      r = random_point();
    } else {
      for (int a = 0; a < D; ++a) {
        r[a] += (kind < 0.8 ? 0.5 : 3.0) * s_.h * U(gen_);
        if (s_.box.inv_period[a] == 0.0) {
          r[a] = std::clamp(r[a], 0.0, s_.box.L[a]);
        } else {
          r[a] -= s_.box.L[a] * std::floor(r[a] / s_.box.L[a]);
          if (r[a] >= s_.box.L[a]) r[a] = 0.0;
        }
      }
    }
    r_[i] = r;
    pad_[i] = random_pad();
    nb_.place(i, r, pad_[i]);
    nb_.rebuild(i);
  }

  // Every list equals the brute-force list, no duplicates, symmetric. Returns the pair count.
  int check() {
    int pairs = 0;
    for (int i = 0; i < s_.n; ++i) {
      std::vector<int> want;
      for (int j = 0; j < s_.n; ++j) {
        if (j == i) continue;
        const double dist = cube_distance(s_.box, r_[i], r_[j], s_.h), reach = pad_[i] + pad_[j];
        EXPECT_GT(std::fabs(dist - reach), 1e-7 * reach) << "test configuration on the threshold";
        if (dist < reach) want.push_back(j);
      }
      std::vector<int> got;
      for (const std::int32_t* e = nb_.begin(i); e != nb_.end(i); ++e) {
        const int j = Neighbours<D>::partner(*e);
        got.push_back(j);
        // the packed image offset turns r0_j - r0_i into the minimum image
        const Vec<D> d = nb_.centre(j) - nb_.centre(i);
        EXPECT_LT((d + nb_.offset(*e) - nb_.image(d)).norm(), 1e-12) << i << " " << j;
      }
      std::sort(got.begin(), got.end());
      EXPECT_EQ(got, want) << "grain " << i;
      if (got != want) return -1;
      for (int j : got) {
        bool back = false;
        for (const std::int32_t* e = nb_.begin(j); e != nb_.end(j); ++e)
          back |= Neighbours<D>::partner(*e) == i;
        EXPECT_TRUE(back) << i << " " << j;
      }
      EXPECT_EQ(nb_.size(i), static_cast<int>(got.size()));
      pairs += static_cast<int>(got.size());
    }
    return pairs / 2;
  }

  Neighbours<D> nb_;

 private:
  Setup<D> s_;
  std::mt19937_64 gen_;
  std::vector<Vec<D>> r_;
  std::vector<double> pad_;
};

template <int D>
Box<D> make_box(double side, unsigned periodic_mask) {
  Box<D> b;
  b.L = Vec<D>::Constant(side);
  b.inv_period = Vec<D>::Zero();
  for (int a = 0; a < D; ++a)
    if (periodic_mask & (1u << a)) b.inv_period[a] = 1.0 / side;
  return b;
}

template <int D>
std::vector<Setup<D>> setups() {
  // 3D: x and z periodic with y walled is the chute; 2D the same with x periodic.
  const unsigned all = (1u << D) - 1, chute = D == 2 ? 1u : 5u;
  const double side = D == 2 ? 20.0 : 8.0;
  const int n = 250;
  std::vector<Setup<D>> v = {
      {make_box<D>(side, all), 0.3, 0.45, 0.6, n},
      {make_box<D>(side, 0u), 0.3, 0.45, 0.6, n},
      {make_box<D>(side, chute), 0.3, 0.45, 0.6, n},
      {make_box<D>(3.0, all), 0.3, 0.45, 0.6, 8},  // one cell per axis
      {make_box<D>(4.0, all), 0.3, 0.45, 0.6, 8},  // two cells per axis: each seen once
  };
  return v;
}

template <class T>
class NeighboursDim : public ::testing::Test {};
using Dims = ::testing::Types<std::integral_constant<int, 2>, std::integral_constant<int, 3>>;
TYPED_TEST_SUITE(NeighboursDim, Dims);

}  // namespace

TYPED_TEST(NeighboursDim, RebuildAllEqualsBruteForce) {
  constexpr int D = TypeParam::value;
  int k = 0;
  for (const Setup<D>& s : setups<D>()) {
    SCOPED_TRACE(testing::Message() << "setup " << k);
    Grid<D> w(s, 100 + k++);
    const int pairs = w.check();
    EXPECT_GT(pairs, s.n / 4);  // the test is not vacuous
  }
}

TYPED_TEST(NeighboursDim, MovesWithRebuildEqualBruteForceAndStaySymmetric) {
  constexpr int D = TypeParam::value;
  int k = 0;
  for (const Setup<D>& s : setups<D>()) {
    SCOPED_TRACE(testing::Message() << "setup " << k);
    Grid<D> w(s, 200 + k++);
    std::mt19937 gen(k);
    std::uniform_int_distribution<int> pick(0, s.n - 1);
    for (int m = 0; m < 100; ++m) {
      w.move(pick(gen));
      ASSERT_GE(w.check(), 0) << "after move " << m;
    }
  }
}

TYPED_TEST(NeighboursDim, ImageIsTheMinimumImage) {
  constexpr int D = TypeParam::value;
  const Box<D> b = make_box<D>(7.0, D == 2 ? 1u : 5u);
  Neighbours<D> nb;
  nb.setup(b.L, b.inv_period, 0.3, 0.6, 1);
  std::mt19937_64 gen(5);
  std::uniform_real_distribution<double> U(-5.0, 5.0);
  for (int k = 0; k < 10000; ++k) {
    Vec<D> d;
    for (int a = 0; a < D; ++a) d[a] = U(gen) * b.L[a];
    const Vec<D> got = nb.image(d), want = min_image_brute(b, d);
    for (int a = 0; a < D; ++a) {
      if (b.inv_period[a] == 0.0) {
        EXPECT_EQ(got[a], d[a]);
      } else {
        EXPECT_LE(std::fabs(got[a]), 0.5 * b.L[a] * (1.0 + 1e-15));
        EXPECT_NEAR(got[a], want[a], 1e-12);
      }
    }
  }
  Vec<D> half = Vec<D>::Zero();
  half[0] = 3.5;
  EXPECT_DOUBLE_EQ(std::fabs(nb.image(half)[0]), 3.5);  // a tie: either image is minimal
}

// No fixed limit: a crowd in one cell (beyond the first widths of cell and list blocks, 8 and
// 8 / 16) is listed in full, and the lists stay complete and symmetric through relisting.
TYPED_TEST(NeighboursDim, CrowdedCellsAndListsWiden) {
  constexpr int D = TypeParam::value;
  const Box<D> b = make_box<D>(10.0, 0u);
  const int n = 100;
  Neighbours<D> nb;
  nb.setup(b.L, b.inv_period, 0.3, 0.6, n);
  for (int i = 0; i < n; ++i) nb.place(i, Vec<D>::Constant(5.0), 0.6);
  nb.rebuild_all(n);
  for (int i = 0; i < n; ++i) ASSERT_EQ(nb.size(i), n - 1) << i;
  for (int i = 0; i < n; i += 7) {
    nb.place(i, Vec<D>::Constant(5.0 + 0.01 * i), 0.6);
    nb.rebuild(i);
  }
  for (int i = 0; i < n; ++i) {
    ASSERT_EQ(nb.size(i), n - 1) << i;
    std::vector<int> got;
    for (const std::int32_t* e = nb.begin(i); e != nb.end(i); ++e)
      got.push_back(Neighbours<D>::partner(*e));
    std::sort(got.begin(), got.end());
    EXPECT_EQ(std::adjacent_find(got.begin(), got.end()), got.end()) << "duplicate in " << i;
    EXPECT_FALSE(std::binary_search(got.begin(), got.end(), i));
  }
}
