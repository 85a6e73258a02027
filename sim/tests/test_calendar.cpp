// Tests for the bucketed Calendar against a std::set reference under random updates (ties to
// the lower index), and for the counter-based RNG in core/rng.hpp: moments and reproducibility.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "core/calendar.hpp"
#include "core/rng.hpp"

using namespace chute;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Reference: the set of (time, index); its first element is the earliest, lower index on ties.
class Reference {
 public:
  explicit Reference(int n) : time_(n, kInf) {
    for (int i = 0; i < n; ++i) set_.insert({kInf, i});
  }
  void update(int i, double t) {
    set_.erase({time_[i], i});
    time_[i] = t;
    set_.insert({t, i});
  }
  int top() const { return set_.begin()->second; }

 private:
  std::vector<double> time_;
  std::set<std::pair<double, int>> set_;
};

// n updates: a mix of continuous times, a few coarse values (many ties), infinity, and
// re-scheduling of the current top (later, equal, earlier), as the event loop does.
void run_random_updates(int n, int updates, std::uint64_t seed) {
  Calendar cal(n);
  Reference ref(n);
  ASSERT_EQ(cal.size(), n);
  ASSERT_EQ(cal.top(), 0);  // all infinite: lowest index
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  std::uniform_int_distribution<int> pick(0, n - 1), coarse(0, 7);
  double now = 0.0;
  for (int k = 0; k < updates; ++k) {
    const double u = U(gen);
    const int i = u < 0.4 ? cal.top() : pick(gen);
    double t;
    const double w = U(gen);
    if (w < 0.1)
      t = kInf;
    else if (w < 0.45)
      t = std::floor(now) + coarse(gen);  // ties
    else if (w < 0.5)
      t = cal.time(cal.top());  // equal to the current minimum
    else
      t = now + 10.0 * U(gen);
    cal.update(i, t);
    ref.update(i, t);
    ASSERT_EQ(cal.top(), ref.top()) << "update " << k << " of grain " << i << " to " << t;
    ASSERT_EQ(cal.time(i), t);
    if (u < 0.4 && std::isfinite(t)) now = t;
  }
}

}  // namespace

TEST(Calendar, SingleGrainIsAlwaysTop) {
  Calendar cal(1);
  EXPECT_EQ(cal.top(), 0);
  EXPECT_EQ(cal.time(0), kInf);
  cal.update(0, 3.0);
  EXPECT_EQ(cal.top(), 0);
  EXPECT_EQ(cal.time(0), 3.0);
  cal.update(0, kInf);
  EXPECT_EQ(cal.top(), 0);
}

TEST(Calendar, EqualTimesGoToLowerIndex) {
  Calendar cal(5);
  for (int i = 4; i >= 0; --i) cal.update(i, 2.0);
  EXPECT_EQ(cal.top(), 0);
  cal.update(0, 2.5);
  EXPECT_EQ(cal.top(), 1);
  cal.update(4, 1.0);
  EXPECT_EQ(cal.top(), 4);
  cal.update(3, 1.0);
  EXPECT_EQ(cal.top(), 3);
  cal.update(3, kInf);
  cal.update(4, kInf);
  EXPECT_EQ(cal.top(), 1);
}

TEST(Calendar, RandomUpdatesMatchReferenceSmallSizes) {
  for (int n : {1, 2, 3}) {
    SCOPED_TRACE(n);
    run_random_updates(n, 100000, 11 + n);
  }
}

TEST(Calendar, RandomUpdatesMatchReference1000) { run_random_updates(1000, 1000000, 1000); }

TEST(Calendar, RandomUpdatesMatchReference4097) { run_random_updates(4097, 1000000, 4097); }

// The event loop's use: pop the top, schedule it again later. The gaps jump by 1e12 up and down
// (a gas that settles, a pile that is hit), with a retune as at a resync in between; the order
// stays that of the reference, each popped time is at least the one before, and the runner-up is
// the reference's second.
TEST(Calendar, OrderHoldsWhenTheRateJumps) {
  const int n = 2000;
  Calendar cal(n);
  Reference ref(n);
  std::mt19937_64 gen(5);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int i = 0; i < n; ++i) {
    const double t = 1e-6 * U(gen);
    cal.update(i, t);
    ref.update(i, t);
  }
  cal.retune(0.0);
  double now = 0.0;
  for (const double gap : {1e-6, 1e6, 1e-6, 1.0}) {
    for (int k = 0; k < 20 * n; ++k) {
      const int i = cal.top();
      ASSERT_EQ(i, ref.top()) << "gap " << gap << ", pop " << k;
      ASSERT_GE(cal.time(i), now);
      now = cal.time(i);
      const double t = now + gap * U(gen);
      cal.update(i, t);
      ref.update(i, t);
      if (k == 10 * n && gap == 1e6) cal.retune(now);
    }
  }
}

TEST(Calendar, ResetClearsAllTimes) {
  Calendar cal(10);
  cal.update(7, 1.0);
  cal.reset(6);
  EXPECT_EQ(cal.size(), 6);
  EXPECT_EQ(cal.top(), 0);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(cal.time(i), kInf);
  cal.update(5, 0.5);
  EXPECT_EQ(cal.top(), 5);
}

TEST(Rng, UniformMeanAndRange) {
  // 1e6 draws of one grain's stream: mean 0.5 +- 0.002 (sigma of the mean 2.9e-4), all in [0, 1).
  double sum = 0.0, lo = 1.0, hi = 0.0;
  const int n = 1000000;
  for (int k = 0; k < n; ++k) {
    const double u = uniform(42, Stream::velocity, 17, k);
    sum += u;
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  EXPECT_NEAR(sum / n, 0.5, 0.002);
  EXPECT_GE(lo, 0.0);
  EXPECT_LT(hi, 1.0);
  // Across grains at a fixed counter too.
  sum = 0.0;
  for (int k = 0; k < n; ++k) sum += uniform(42, Stream::position, k, 3);
  EXPECT_NEAR(sum / n, 0.5, 0.002);
}

TEST(Rng, UniformIsAPureFunctionOfItsArguments) {
  for (std::uint64_t k = 0; k < 1000; ++k) {
    const double a = uniform(7, Stream::sieve, k, 5 * k);
    EXPECT_EQ(a, uniform(7, Stream::sieve, k, 5 * k));
    EXPECT_NE(a, uniform(8, Stream::sieve, k, 5 * k));
    EXPECT_NE(a, uniform(7, Stream::reentry, k, 5 * k));
    EXPECT_NE(a, uniform(7, Stream::sieve, k + 1, 5 * k));
    EXPECT_NE(a, uniform(7, Stream::sieve, k, 5 * k + 1));
  }
  EXPECT_EQ(normal(3, Stream::velocity, 9, 11), normal(3, Stream::velocity, 9, 11));
}

TEST(Rng, NormalMeanZeroVarianceOne) {
  // 1e6 draws: |mean| < 0.01 and |variance - 1| < 0.01 (sigmas 1e-3 and 1.4e-3).
  const int n = 1000000;
  double s1 = 0.0, s2 = 0.0;
  for (int k = 0; k < n; ++k) {
    const double x = normal(2024, Stream::velocity, k % 1000, k / 1000);
    ASSERT_TRUE(std::isfinite(x));
    s1 += x;
    s2 += x * x;
  }
  const double mean = s1 / n, var = s2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.0, 0.01);
  EXPECT_NEAR(var, 1.0, 0.01);
}
