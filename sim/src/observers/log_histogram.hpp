// Bin indexing for histograms kept as flat count arrays: logarithmic (one log and a multiply)
// and linear (one multiply), both with slots for out-of-range values so no event is dropped.
#pragma once
#include <cmath>
#include <cstdint>
#include <vector>

namespace chute {

// Logarithmic bins from lo, per_decade per decade: edge k = lo 10^(k/per_decade), k = 0 .. n,
// n = ceil(per_decade log10(hi/lo)) so the last edge is hi rounded up to a whole bin.
// slot(x): 0 underflow (x < lo, also 0 and NaN), 1 .. n the bins, n + 1 overflow; size() = n + 2.
class LogBins {
 public:
  LogBins() = default;
  LogBins(double lo, double hi, int per_decade)
      : lo_(lo),
        log_lo_(std::log(lo)),
        scale_(per_decade / std::log(10.0)),
        n_(static_cast<int>(std::ceil(per_decade * std::log10(hi / lo) - 1e-9))),
        per_decade_(per_decade) {
    if (n_ < 1) n_ = 1;
  }
  int slot(double x) const {
    if (!(x >= lo_)) return 0;
    const double k = (std::log(x) - log_lo_) * scale_;
    return k >= n_ ? n_ + 1 : 1 + static_cast<int>(k);
  }
  int bins() const { return n_; }
  int size() const { return n_ + 2; }
  std::vector<double> edges() const {
    std::vector<double> e(n_ + 1);
    for (int k = 0; k <= n_; ++k) e[k] = lo_ * std::pow(10.0, static_cast<double>(k) / per_decade_);
    return e;
  }

 private:
  double lo_ = 1.0, log_lo_ = 0.0, scale_ = 1.0;
  int n_ = 1, per_decade_ = 1;
};

// Linear bins on [0, max]: slot(x) = floor(x n / max) for 0 <= x < max, max itself in the last
// bin, n for x > max (overflow); size() = n + 1. Negative x does not occur (intervals).
class LinBins {
 public:
  LinBins() = default;
  LinBins(double max, int n) : max_(max), scale_(n / max), n_(n) {}
  int slot(double x) const {
    if (!(x <= max_)) return n_;
    const int k = static_cast<int>(x * scale_);
    return k < n_ ? k : n_ - 1;
  }
  int bins() const { return n_; }
  int size() const { return n_ + 1; }
  std::vector<double> edges() const {
    std::vector<double> e(n_ + 1);
    for (int k = 0; k <= n_; ++k) e[k] = max_ * k / n_;
    return e;
  }

 private:
  double max_ = 1.0, scale_ = 1.0;
  int n_ = 1;
};

// Counts of `rows` histograms of `cols` slots each, row-major: one row per (cut-off, block).
struct CountTable {
  int rows = 0, cols = 0;
  std::vector<std::int64_t> c;
  CountTable() = default;
  CountTable(int r, int k) : rows(r), cols(k), c(static_cast<std::size_t>(r) * k, 0) {}
  void add(int row, int slot) { ++c[static_cast<std::size_t>(row) * cols + slot]; }
  std::int64_t at(int row, int slot) const {
    return c[static_cast<std::size_t>(row) * cols + slot];
  }
};

}  // namespace chute
