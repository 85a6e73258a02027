#include "app/watch.hpp"

#include <algorithm>
#include <cstdio>

namespace chute {
namespace {
volatile std::sig_atomic_t stop_signal = 0;
extern "C" void on_stop_signal(int sig) { stop_signal = sig; }
}  // namespace

std::optional<std::string> StallWatch::check(long long events, double t, int n) {
  const auto now = Clock::now();
  const double wall = std::chrono::duration<double>(now - wall0_).count();
  if (t0_ >= 0.0 && wall < window_) return std::nullopt;
  std::optional<std::string> stall;
  if (t0_ >= 0.0) {
    const double dt = t - t0_;
    const double rate = (events - events0_) / (n * std::max(dt, 1e-300));
    if (rate > rate_) {
      char msg[720];
      std::snprintf(
          msg, sizeof msg,
          "stalled at t = %.6g: simulated time advanced %.3g in the last %.0f s of wall clock "
          "(%.3g events per grain per time unit, above [run] stall_rate = %.3g; a flowing chute "
          "makes about 1e2). Grains at rest on grains at rest keep colliding (a settling pile in "
          "inelastic collapse): switch the rest rule on or raise it ([gravity] sleep_speed, "
          "docs/model.md), or try the TC model ([restitution] tc); a checkpoint was written, and "
          "--resume continues this scene from it",
          t, dt, wall, rate, rate_);
      stall = msg;
    }
  }
  wall0_ = now;
  t0_ = t;
  events0_ = events;
  return stall;
}

void catch_stop_signals() {
  std::signal(SIGTERM, on_stop_signal);
  std::signal(SIGUSR1, on_stop_signal);
}

bool stop_requested() { return stop_signal != 0; }

}  // namespace chute
