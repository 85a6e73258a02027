// Neighbour boxes: grain i owns the cube |x - r0_i|_inf <= h; two grains are neighbours when their
// cubes come closer than the sum of their (padded) radii, so a pair outside the list cannot collide
// before one of them leaves its cube. Built from a cell grid keyed by the cube centres r0.
// An entry packs the partner and its periodic image: (partner << 5) | image code; positions are
// not wrapped while a grain stays in its cube, so the image of a listed pair cannot change.
#pragma once
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/vec.hpp"

namespace chute {

template <int D>
class Neighbours {
 public:
  static constexpr int kCap = D == 2 ? 32 : 64;

  // L: box; inv_period: 1/L on periodic axes, 0 elsewhere; h: cube half-width;
  // reach: the largest padded radius any grain can have.
  void setup(const Vec<D>& L, const Vec<D>& inv_period, double h, double reach, int n) {
    L_ = L;
    inv_period_ = inv_period;
    h_ = h;
    const double cell_min = 2.0 * reach + 2.0 * h;
    ncells_ = 1;
    for (int a = 0; a < D; ++a) {
      n_[a] = std::max(1, static_cast<int>(std::floor(L[a] / cell_min)));
      cell_[a] = L[a] / n_[a];
      stride_[a] = ncells_;
      ncells_ *= n_[a];
    }
    if (n >= (1 << 26)) throw std::runtime_error("more than 2^26 grains");
    for (int code = 0; code < 27; ++code) {
      int c = code;
      for (int a = 0; a < 3; ++a, c /= 3)
        if (a < D) offset_[code][a] = (c % 3 - 1) * L[a];
    }
    head_.assign(ncells_, -1);
    next_.assign(n, -1);
    prev_.assign(n, -1);
    cell_of_.assign(n, -1);
    r0_.assign(n, Vec<D>::Zero());
    pad_.assign(n, 0.0);
    count_.assign(n, 0);
    list_.assign(static_cast<std::size_t>(n) * kCap, 0);
  }

  const Vec<D>& centre(int i) const { return r0_[i]; }
  void clear() {  // no grain placed, no lists
    std::fill(head_.begin(), head_.end(), -1);
    std::fill(cell_of_.begin(), cell_of_.end(), -1);
    std::fill(count_.begin(), count_.end(), 0);
  }
  int cell_count() const { return ncells_; }
  int cell_index(const Vec<D>& r) const {
    int idx = 0;
    for (int a = 0; a < D; ++a) idx += axis_cell(r[a], a) * stride_[a];
    return idx;
  }
  double h() const { return h_; }
  int size(int i) const { return count_[i]; }
  const std::int32_t* begin(int i) const { return &list_[static_cast<std::size_t>(i) * kCap]; }
  const std::int32_t* end(int i) const { return begin(i) + count_[i]; }
  static int partner(std::int32_t entry) { return entry >> 5; }
  // Offset to add to r_partner - r_i for the minimum image of a listed pair.
  const Vec<D>& offset(std::int32_t entry) const { return offset_[entry & 31]; }

  // Minimum-image difference b - a (periodic axes only).
  Vec<D> image(Vec<D> d) const {
    for (int a = 0; a < D; ++a) d[a] -= L_[a] * std::nearbyint(d[a] * inv_period_[a]);
    return d;
  }

  // Re-centre i's cube at r (already wrapped into the box) with padded radius pad; relink.
  void place(int i, const Vec<D>& r, double pad) {
    unlink(i);
    r0_[i] = r;
    pad_[i] = pad;
    const int c = cell_index(r);
    cell_of_[i] = c;
    prev_[i] = -1;
    next_[i] = head_[c];
    if (head_[c] >= 0) prev_[head_[c]] = i;
    head_[c] = i;
  }

  // Rebuild i's list after place(): drop i from old partners, scan the cells around r0_i.
  void rebuild(int i) {
    for (const std::int32_t* k = begin(i); k != end(i); ++k) remove_from(partner(*k), i);
    count_[i] = 0;
    for_cells_around(r0_[i], [&](int j) {
      if (j != i) link(i, j);
    });
  }

  // Take i out of the grid and out of every list (a grain leaving the box); place() puts it back.
  void remove(int i) {
    for (const std::int32_t* k = begin(i); k != end(i); ++k) remove_from(partner(*k), i);
    count_[i] = 0;
    unlink(i);
  }

  // All lists from scratch (after every grain in the box was placed; unplaced grains get none).
  void rebuild_all(int n) {
    std::fill(count_.begin(), count_.end(), 0);
    for (int i = 0; i < n; ++i)
      if (cell_of_[i] >= 0)
        for_cells_around(r0_[i], [&](int j) {
          if (j > i) link(i, j);
        });
  }

  // Call f(j) for every grain whose cube centre lies in the 3^D cells around point r.
  template <class F>
  void for_cells_around(const Vec<D>& r, F&& f) const {
    std::array<int, D> c;
    for (int a = 0; a < D; ++a) c[a] = axis_cell(r[a], a);
    int cells[27], nc = 0;
    std::array<int, D> o;
    o.fill(-1);
    while (true) {
      int idx = 0;
      bool ok = true;
      for (int a = 0; a < D && ok; ++a) {
        int k = c[a] + o[a];
        if (inv_period_[a] != 0.0)
          k = (k + n_[a]) % n_[a];
        else if (k < 0 || k >= n_[a])
          ok = false;
        idx += k * stride_[a];
      }
      if (ok) {
        bool seen = false;
        for (int q = 0; q < nc; ++q) seen |= cells[q] == idx;
        if (!seen) cells[nc++] = idx;
      }
      int a = 0;
      while (a < D && ++o[a] > 1) o[a++] = -1;
      if (a == D) break;
    }
    for (int q = 0; q < nc; ++q)
      for (int j = head_[cells[q]]; j >= 0; j = next_[j]) f(j);
  }

 private:
  int axis_cell(double x, int a) const {
    const int k = static_cast<int>(std::floor(x / cell_[a]));
    return std::min(std::max(k, 0), n_[a] - 1);
  }
  void unlink(int i) {
    const int c = cell_of_[i];
    if (c < 0) return;
    if (prev_[i] >= 0)
      next_[prev_[i]] = next_[i];
    else
      head_[c] = next_[i];
    if (next_[i] >= 0) prev_[next_[i]] = prev_[i];
    cell_of_[i] = -1;
  }
  // List i and j for each other if their cubes come closer than the sum of the pads.
  void link(int i, int j) {
    Vec<D> d = r0_[j] - r0_[i];
    int code = 0, place = 1;
    double s2 = 0.0;
    for (int a = 0; a < D; ++a, place *= 3) {
      const double shift = -std::nearbyint(d[a] * inv_period_[a]);
      d[a] += shift * L_[a];
      code += (static_cast<int>(shift) + 1) * place;
      const double gap = std::max(0.0, std::abs(d[a]) - 2.0 * h_);
      s2 += gap * gap;
    }
    const double reach = (pad_[i] + pad_[j]) * (1.0 + 1e-9);
    if (s2 >= reach * reach) return;
    push(i, (j << 5) | code);
    push(j, (i << 5) | (kMirror - code));
  }
  static constexpr int kMirror = D == 2 ? 8 : 26;  // code of the opposite image
  void push(int i, std::int32_t entry) {
    if (count_[i] == kCap)
      throw std::runtime_error("neighbour list of grain " + std::to_string(i) + " exceeds " +
                               std::to_string(kCap) + " entries: lower run.shell");
    list_[static_cast<std::size_t>(i) * kCap + count_[i]++] = entry;
  }
  void remove_from(int k, int i) {
    std::int32_t* b = &list_[static_cast<std::size_t>(k) * kCap];
    for (int q = 0; q < count_[k]; ++q)
      if (partner(b[q]) == i) {
        b[q] = b[--count_[k]];
        return;
      }
  }

  Vec<D> L_, inv_period_;
  double h_ = 0.0;
  std::array<int, D> n_{}, stride_{};
  std::array<double, D> cell_{};
  int ncells_ = 0;
  std::vector<std::int32_t> head_, next_, prev_, cell_of_, count_, list_;
  std::vector<Vec<D>> r0_;
  std::vector<double> pad_;
  std::array<Vec<D>, 27> offset_{};
};

}  // namespace chute
