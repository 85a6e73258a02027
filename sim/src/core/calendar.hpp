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
    tree_.assign(2 * leaves_, Node{kInf, -1});
    for (int i = 0; i < n; ++i) tree_[leaves_ + i].i = i;
    for (int k = leaves_ - 1; k >= 1; --k) tree_[k] = winner(tree_[2 * k], tree_[2 * k + 1]);
  }

  int size() const { return n_; }
  int top() const { return tree_[1].i; }
  double time(int i) const { return tree_[leaves_ + i].t; }

  // Each node holds its subtree's winner (time and grain), so a level costs one cache line.
  void update(int i, double t) {
    int k = leaves_ + i;
    tree_[k].t = t;
    for (k >>= 1; k >= 1; k >>= 1) {
      const Node w = winner(tree_[2 * k], tree_[2 * k + 1]);
      if (w.i == tree_[k].i && w.t == tree_[k].t) break;  // nothing above can change
      tree_[k] = w;
    }
  }

 private:
  static constexpr double kInf = __builtin_inf();
  struct Node {
    double t;
    std::int32_t i;
  };
  // The left subtree holds the lower indices, so an equal time keeps the left one.
  static Node winner(const Node& a, const Node& b) { return b.t < a.t ? b : a; }
  int n_ = 0, leaves_ = 1;
  std::vector<Node> tree_;
};

}  // namespace chute
