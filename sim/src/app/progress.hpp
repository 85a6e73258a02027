// The progress line of `chute run` on stderr, from the engine's tick hook: at most one every
// `every` wall-clock seconds, with the simulated time t out of t_total, the events per second
// since the last line and the time left at the rate since the start (t_start: a resumed run's).
#pragma once
#include <chrono>
#include <cstdio>

namespace chute {

class ProgressLine {
 public:
  ProgressLine(double every, double t_total, double t_start, long long events)
      : every_(every), t_total_(t_total), t_start_(t_start), events_(events) {}

  void tick(double t, long long events) {
    const double wall = std::chrono::duration<double>(Clock::now() - wall0_).count();
    if (wall - last_wall_ < every_) return;
    const double rate = (events - events_) / (wall - last_wall_);
    const double frac = t_total_ > 0.0 ? t / t_total_ : 0.0;
    const double eta = t > t_start_ ? wall * (t_total_ - t) / (t - t_start_) : 0.0;
    std::fprintf(stderr, "t = %.4g / %.4g (%.1f%%), %.3g events/s, ETA %.0f s\n", t, t_total_,
                 100.0 * frac, rate, eta);
    last_wall_ = wall;
    events_ = events;
  }

 private:
  using Clock = std::chrono::steady_clock;
  double every_, t_total_, t_start_, last_wall_ = 0.0;
  long long events_;
  Clock::time_point wall0_ = Clock::now();
};

}  // namespace chute
