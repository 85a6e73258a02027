// Event calendar: one pending time per grain; top() is the grain with the earliest time, ties
// broken by the lower index (all times infinite: grain 0). A bucketed calendar (G. Paul, 2007):
// time is cut into buckets of width w from T0; bucket b = floor((t - T0) / w) of an event is the
// same function of t everywhere, so it never decreases as t grows. The events of the current
// bucket c and of any earlier one sit in a small binary heap ordered by (t, index); those of the
// next B buckets in B unsorted lists (a ring); later ones in one overflow list, re-binned each time
// the ring turns; infinite times in none. Update and pop are O(1) on average: the heap holds the
// few events of one bucket. retune() picks w from the pending times (about 8 events per bucket).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace chute {

class Calendar {
 public:
  explicit Calendar(int n = 0) { reset(n); }

  // n grains, every time infinite; bucket width and origin kept.
  void reset(int n) {
    n_ = n;
    t_.assign(n, kInf);
    next_.assign(n, -1);
    prev_.assign(n, -1);
    loc_.assign(n, kNone);
    hpos_.assign(n, -1);
    heap_.clear();
    if (ring_.empty()) ring_.assign(kMinBuckets, -1);
    std::fill(ring_.begin(), ring_.end(), -1);
    overflow_ = -1;
    c_ = 0.0;
    listed_ = 0;
    turn_events_ = 0;
  }

  int size() const { return n_; }
  double time(int i) const { return t_[i]; }

  int top() {
    while (heap_.empty())
      if (!advance()) return 0;  // every time is infinite
    return heap_[0];
  }

  // The runner-up of the current bucket (the likely next top), or -1 when it has none.
  int second() const {
    const std::size_t n = heap_.size();
    if (n < 2) return -1;
    return n == 2 || before(heap_[1], heap_[2]) ? heap_[1] : heap_[2];
  }

  void update(int i, double t) {
    take(i);
    t_[i] = t;
    put(i);
  }

  // Bucket width from the pending finite times after `now`: 8 / (pending events per unit time),
  // the rate taken as (their number) / (their mean time ahead); a ring of about half as many
  // buckets as pending events; every event binned again from T0 = now.
  void retune(double now) {
    int k = 0;
    for (int i = 0; i < n_; ++i) k += t_[i] != kInf;
    double ahead = 0.0;  // mean time ahead, summed as terms of the mean so that it stays finite
    for (int i = 0; i < n_; ++i)
      if (t_[i] != kInf) ahead += std::min(std::max(t_[i] - now, 0.0), 1e300) / k;
    if (ahead > 0.0) width_ = 8.0 * ahead / k;
    int b = kMinBuckets;
    while (b < k / 2) b <<= 1;
    ring_.assign(b, -1);
    t0_ = now;
    inv_width_ = 1.0 / width_;
    turn_events_ = 0;
    heap_.clear();
    overflow_ = -1;
    c_ = 0.0;
    listed_ = 0;
    for (int i = 0; i < n_; ++i) {
      loc_[i] = kNone;
      put(i);
    }
  }

 private:
  static constexpr double kInf = __builtin_inf();
  static constexpr int kMinBuckets = 16;
  // loc_[i]: a ring slot (>= 0), or one of these.
  static constexpr std::int32_t kNone = -1, kHeap = -2, kOverflow = -3;

  double bucket(double t) const { return std::floor((t - t0_) * inv_width_); }
  int buckets() const { return static_cast<int>(ring_.size()); }
  bool before(int a, int b) const { return t_[a] < t_[b] || (t_[a] == t_[b] && a < b); }

  void put(int i) {
    const double t = t_[i];
    if (t == kInf) return;
    const double b = bucket(t);
    if (!(b > c_)) {  // this bucket or an earlier one (or NaN-free round-off below T0)
      ++turn_events_;
      loc_[i] = kHeap;
      hpos_[i] = static_cast<int>(heap_.size());
      heap_.push_back(i);
      sift_up(hpos_[i]);
      return;
    }
    ++listed_;
    if (b < c_ + buckets()) {
      const int s = static_cast<int>(static_cast<std::int64_t>(b) & (buckets() - 1));
      link(i, ring_[s], s);
    } else {
      link(i, overflow_, kOverflow);
    }
  }

  void take(int i) {
    const std::int32_t l = loc_[i];
    if (l == kNone) return;
    loc_[i] = kNone;
    if (l == kHeap) {
      const int p = hpos_[i];
      const int last = heap_.back();
      heap_.pop_back();
      if (last == i) return;
      heap_[p] = last;
      hpos_[last] = p;
      sift_up(p);
      sift_down(hpos_[last]);
      return;
    }
    --listed_;
    if (prev_[i] >= 0)
      next_[prev_[i]] = next_[i];
    else
      (l == kOverflow ? overflow_ : ring_[l]) = next_[i];
    if (next_[i] >= 0) prev_[next_[i]] = prev_[i];
  }

  void link(int i, std::int32_t& head, std::int32_t where) {
    loc_[i] = where;
    prev_[i] = -1;
    next_[i] = head;
    if (head >= 0) prev_[head] = i;
    head = i;
  }

  // Into the next bucket: its list into the heap; at a turn of the ring the overflow is binned
  // again, and a ring far from 8 events per bucket is retuned. False when nothing is pending.
  bool advance() {
    if (listed_ == 0) return false;
    c_ += 1.0;
    const int s = static_cast<int>(static_cast<std::int64_t>(c_) & (buckets() - 1));
    if (s == 0) {
      const double per_bucket = static_cast<double>(turn_events_) / buckets();
      if (per_bucket < 0.5 || per_bucket > 500.0) {
        retune(t0_ + c_ * width_);
        return true;
      }
      turn_events_ = 0;
      std::int32_t e = overflow_;
      overflow_ = -1;
      while (e >= 0) {
        const std::int32_t nx = next_[e];
        --listed_;
        loc_[e] = kNone;
        put(e);
        e = nx;
      }
    }
    std::int32_t e = ring_[s];
    ring_[s] = -1;
    while (e >= 0) {
      const std::int32_t nx = next_[e];
      --listed_;
      ++turn_events_;
      loc_[e] = kHeap;
      hpos_[e] = static_cast<int>(heap_.size());
      heap_.push_back(e);
      sift_up(hpos_[e]);
      e = nx;
    }
    return true;
  }

  void sift_up(int p) {
    const int x = heap_[p];
    while (p > 0) {
      const int q = (p - 1) / 2;
      if (!before(x, heap_[q])) break;
      heap_[p] = heap_[q];
      hpos_[heap_[p]] = p;
      p = q;
    }
    heap_[p] = x;
    hpos_[x] = p;
  }
  void sift_down(int p) {
    const int n = static_cast<int>(heap_.size()), x = heap_[p];
    while (true) {
      int q = 2 * p + 1;
      if (q >= n) break;
      if (q + 1 < n && before(heap_[q + 1], heap_[q])) ++q;
      if (!before(heap_[q], x)) break;
      heap_[p] = heap_[q];
      hpos_[heap_[p]] = p;
      p = q;
    }
    heap_[p] = x;
    hpos_[x] = p;
  }

  int n_ = 0;
  std::vector<double> t_;
  std::vector<std::int32_t> next_, prev_, loc_, hpos_, heap_, ring_;
  std::int32_t overflow_ = -1;
  double t0_ = 0.0, width_ = 1.0, inv_width_ = 1.0, c_ = 0.0;  // c_: the current bucket
  long long listed_ = 0;       // events in the ring and the overflow
  long long turn_events_ = 0;  // events that reached the heap since the ring last turned
};

}  // namespace chute
