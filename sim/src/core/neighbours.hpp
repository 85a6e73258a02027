// Neighbour boxes: grain i owns the cube |x - r0_i|_inf <= h; two grains are neighbours when their
// cubes come closer than the sum of their (padded) radii, so a pair outside the list cannot collide
// before one of them leaves its cube. Built from a cell grid keyed by the cube centres r0.
// An entry packs the partner and its periodic image: (partner << 5) | image code; positions are
// not wrapped while a grain stays in its cube, so the image of a listed pair cannot change.
// Layout for the cache: a grain's list is one block, its count in the first slot; a cell is one
// block of member indices, newest last; a cube's centre and pad share a record. Blocks widen
// (every block at once) when one is full, so no list or cell has a fixed limit.
#pragma once
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "core/vec.hpp"

namespace chute {

template <int D>
class Neighbours {
 public:
  // L: box; inv_period: 1/L on periodic axes, 0 elsewhere; h: cube half-width;
  // reach: the largest padded radius any grain can have.
  void setup(const Vec<D>& L, const Vec<D>& inv_period, double h, double reach, int n) {
    L_ = L;
    inv_period_ = inv_period;
    h_ = h;
    cell_min_ = 2.0 * reach + 2.0 * h;
    lo_ = Vec<D>::Zero();
    grid(L);
    if (n >= (1 << 26)) throw std::runtime_error("more than 2^26 grains");
    for (int code = 0; code < 27; ++code) {
      int c = code;
      for (int a = 0; a < 3; ++a, c /= 3)
        if (a < D) offset_[code][a] = (c % 3 - 1) * L[a];
    }
    n_grains_ = n;
    cell_width_ = kCellWidth;
    cells_.assign(static_cast<std::size_t>(ncells_) * cell_width_, 0);
    cell_of_.assign(n, -1);
    cube_.assign(n, Cube{});
    list_width_ = kListWidth;
    list_.assign(static_cast<std::size_t>(n) * list_width_, 0);
  }

  const Vec<D>& centre(int i) const { return cube_[i].r0; }
  // The grid covers [lo, hi) along the non-periodic axis a (the box, or more when the cubes drift
  // along a); every grain is taken out of it. Centres beyond the grid sit in its end cells.
  void span(int a, double lo, double hi) {
    Vec<D> extent = L_;
    extent[a] = hi - lo;
    lo_[a] = lo;
    const int before = ncells_;
    grid(extent);
    if (ncells_ != before) cells_.assign(static_cast<std::size_t>(ncells_) * cell_width_, 0);
    clear();
  }
  void clear() {  // no grain placed, no lists
    std::fill(cells_.begin(), cells_.end(), 0);
    std::fill(cell_of_.begin(), cell_of_.end(), -1);
    for (int i = 0; i < n_grains_; ++i) block(i)[0] = 0;
  }
  int cell_count() const { return ncells_; }
  int cell_index(const Vec<D>& r) const {
    int idx = 0;
    for (int a = 0; a < D; ++a) idx += axis_cell(r[a], a) * stride_[a];
    return idx;
  }
  double h() const { return h_; }
  int size(int i) const { return block(i)[0]; }
  const std::int32_t* begin(int i) const { return block(i) + 1; }
  const std::int32_t* end(int i) const { return begin(i) + block(i)[0]; }
  // Where grain i's list lives (to prefetch it).
  const void* list_address(int i) const { return block(i); }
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
    cube_[i] = Cube{r, pad};
    const int c = cell_index(r);
    cell_of_[i] = c;
    std::int32_t* m = cell(c);
    if (m[0] == cell_width_ - 1) {
      widen(cells_, ncells_, cell_width_);
      m = cell(c);
    }
    m[++m[0]] = i;
  }

  // Rebuild i's list after place(): drop i from old partners, scan the cells around r0_i.
  void rebuild(int i) {
    for (const std::int32_t* k = begin(i); k != end(i); ++k) __builtin_prefetch(block(partner(*k)));
    for (const std::int32_t* k = begin(i); k != end(i); ++k) remove_from(partner(*k), i);
    block(i)[0] = 0;
    // Gather the candidates first and ask for their cubes at once: the misses overlap.
    scratch_.clear();
    for_cells_around(cube_[i].r0, [&](int j) {
      if (j != i) {
        __builtin_prefetch(&cube_[j]);
        scratch_.push_back(j);
      }
    });
    for (const int j : scratch_) link(i, j);
  }

  // Take i out of the grid and out of every list (a grain leaving the box); place() puts it back.
  void remove(int i) {
    for (const std::int32_t* k = begin(i); k != end(i); ++k) remove_from(partner(*k), i);
    block(i)[0] = 0;
    unlink(i);
  }

  // All lists from scratch (after every grain in the box was placed; unplaced grains get none).
  void rebuild_all(int n) {
    for (int i = 0; i < n; ++i) block(i)[0] = 0;
    for (int i = 0; i < n; ++i)
      if (cell_of_[i] >= 0)
        for_cells_around(cube_[i].r0, [&](int j) {
          if (j > i) link(i, j);
        });
  }

  // Call f(j) for every grain whose cube centre lies in the 3^D cells around point r, each cell's
  // members newest first.
  template <class F>
  void for_cells_around(const Vec<D>& r, F&& f) const {
    // Per axis the cells at offsets -1, 0, +1 (wrapped on a periodic axis, dropped past a wall,
    // each once when the grid is narrower than 3); their products, axis 0 fastest.
    int axis_cells[D][3] = {}, na[D] = {};
    for (int a = 0; a < D; ++a) {
      const int c = axis_cell(r[a], a);
      na[a] = 0;
      for (int o = -1; o <= 1; ++o) {
        int k = c + o;
        if (inv_period_[a] != 0.0) {
          if (k < 0) k += n_[a];
          if (k >= n_[a]) k -= n_[a];
        } else if (k < 0 || k >= n_[a]) {
          continue;
        }
        k *= stride_[a];
        bool seen = false;
        for (int q = 0; q < na[a]; ++q) seen |= axis_cells[a][q] == k;
        if (!seen) axis_cells[a][na[a]++] = k;
      }
    }
    int cells[27], nc = 0;
    if constexpr (D == 2) {
      for (int y = 0; y < na[1]; ++y)
        for (int x = 0; x < na[0]; ++x) cells[nc++] = axis_cells[0][x] + axis_cells[1][y];
    } else {
      for (int z = 0; z < na[2]; ++z)
        for (int y = 0; y < na[1]; ++y)
          for (int x = 0; x < na[0]; ++x)
            cells[nc++] = axis_cells[0][x] + axis_cells[1][y] + axis_cells[2][z];
    }
    for (int q = 0; q < nc; ++q) __builtin_prefetch(cell(cells[q]));  // the misses overlap
    for (int q = 0; q < nc; ++q) {
      const std::int32_t* m = cell(cells[q]);
      for (int k = m[0]; k >= 1; --k) f(m[k]);
    }
  }

 private:
  static constexpr int kListWidth =
      D == 2 ? 8 : 16;                  // first width of a list block (count + entries)
  static constexpr int kCellWidth = 8;  // first width of a cell block (count + members)
  struct Cube {
    Vec<D> r0 = Vec<D>::Zero();  // centre
    double pad = 0.0;            // padded radius of the grain it holds
  };

  std::int32_t* block(int i) { return &list_[static_cast<std::size_t>(i) * list_width_]; }
  const std::int32_t* block(int i) const {
    return &list_[static_cast<std::size_t>(i) * list_width_];
  }
  std::int32_t* cell(int c) { return &cells_[static_cast<std::size_t>(c) * cell_width_]; }
  const std::int32_t* cell(int c) const {
    return &cells_[static_cast<std::size_t>(c) * cell_width_];
  }
  // Every block of v (count blocks of width w) twice as wide, contents kept.
  static void widen(std::vector<std::int32_t>& v, int count, int& w) {
    const int w2 = 2 * w;
    v.resize(static_cast<std::size_t>(count) * w2);
    for (int b = count - 1; b >= 0; --b) {
      std::int32_t* from = &v[static_cast<std::size_t>(b) * w];
      std::int32_t* to = &v[static_cast<std::size_t>(b) * w2];
      std::copy_backward(from, from + w, to + w);
    }
    w = w2;
  }
  void grid(const Vec<D>& extent) {  // cells at least cell_min_ wide over the extent
    ncells_ = 1;
    for (int a = 0; a < D; ++a) {
      n_[a] = std::max(1, static_cast<int>(std::floor(extent[a] / cell_min_)));
      cell_[a] = extent[a] / n_[a];
      stride_[a] = ncells_;
      ncells_ *= n_[a];
    }
  }
  int axis_cell(double x, int a) const {
    const int k = static_cast<int>(std::floor((x - lo_[a]) / cell_[a]));
    return std::min(std::max(k, 0), n_[a] - 1);
  }
  void unlink(int i) {  // out of its cell, the order of the others kept
    const int c = cell_of_[i];
    if (c < 0) return;
    std::int32_t* m = cell(c);
    int k = 1;
    while (m[k] != i) ++k;
    std::copy(m + k + 1, m + m[0] + 1, m + k);
    --m[0];
    cell_of_[i] = -1;
  }
  // List i and j for each other if their cubes come closer than the sum of the pads.
  void link(int i, int j) {
    Vec<D> d = cube_[j].r0 - cube_[i].r0;
    int code = 0, place = 1;
    double s2 = 0.0;
    for (int a = 0; a < D; ++a, place *= 3) {
      const double shift = -std::nearbyint(d[a] * inv_period_[a]);
      d[a] += shift * L_[a];
      code += (static_cast<int>(shift) + 1) * place;
      const double gap = std::max(0.0, std::abs(d[a]) - 2.0 * h_);
      s2 += gap * gap;
    }
    const double reach = (cube_[i].pad + cube_[j].pad) * (1.0 + 1e-9);
    if (s2 >= reach * reach) return;
    push(i, (j << 5) | code);
    push(j, (i << 5) | (kMirror - code));
  }
  static constexpr int kMirror = D == 2 ? 8 : 26;  // code of the opposite image
  void push(int i, std::int32_t entry) {
    if (block(i)[0] == list_width_ - 1) widen(list_, n_grains_, list_width_);
    std::int32_t* b = block(i);
    b[++b[0]] = entry;
  }
  void remove_from(int k, int i) {
    std::int32_t* b = block(k);
    for (int q = 1; q <= b[0]; ++q)
      if (partner(b[q]) == i) {
        b[q] = b[b[0]--];
        return;
      }
  }

  Vec<D> L_, inv_period_, lo_ = Vec<D>::Zero();  // lo_: where the grid starts on each axis
  double h_ = 0.0, cell_min_ = 0.0;
  std::array<int, D> n_{}, stride_{};
  std::array<double, D> cell_{};
  int ncells_ = 0, n_grains_ = 0, cell_width_ = kCellWidth, list_width_ = kListWidth;
  std::vector<std::int32_t> cells_, cell_of_, list_;
  std::vector<Cube> cube_;
  std::vector<int> scratch_;  // rebuild(): the candidates around a cube
  std::array<Vec<D>, 27> offset_{};
};

}  // namespace chute
