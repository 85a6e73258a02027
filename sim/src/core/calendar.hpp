// Event calendar: one pending time per grain; top() is the grain with the earliest time,
// ties broken by the lower index. Complete binary tournament tree: update O(log N), top O(1).
#pragma once
#include <cstdint>
#include <vector>

namespace chute {

class Calendar {
 public:
  explicit Calendar(int n = 0) { reset(n); }

  void reset(int n) {
    n_ = n;
    leaves_ = 1;
    while (leaves_ < n) leaves_ <<= 1;
    time_.assign(n, kInf);
    node_.assign(2 * leaves_, -1);
    for (int i = 0; i < n; ++i) node_[leaves_ + i] = i;
    for (int k = leaves_ - 1; k >= 1; --k) node_[k] = winner(node_[2 * k], node_[2 * k + 1]);
  }

  int size() const { return n_; }
  int top() const { return node_[1]; }
  double time(int i) const { return time_[i]; }

  void update(int i, double t) {
    time_[i] = t;
    int k = (leaves_ + i) >> 1;
    while (k >= 1) {
      const int w = winner(node_[2 * k], node_[2 * k + 1]);
      if (node_[k] == w && w != i) break;  // nothing above can change
      node_[k] = w;
      k >>= 1;
    }
  }

 private:
  static constexpr double kInf = __builtin_inf();
  int winner(int a, int b) const {
    if (b < 0) return a;
    if (a < 0) return b;
    return time_[b] < time_[a] ? b : a;  // equal times: lower index (a < b) wins
  }
  int n_ = 0, leaves_ = 1;
  std::vector<double> time_;
  std::vector<std::int32_t> node_;
};

}  // namespace chute
