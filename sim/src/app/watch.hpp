// Watchdogs of a run, called from the engine's tick hook (every 2^16 events).
// Stall: over a window of `window` wall-clock seconds, more than `rate` events per grain per
// simulated time unit (a flowing chute makes about 1e2): simulated time is not advancing at a
// useful rate. Signals: SIGTERM or SIGUSR1 (a batch system's time limit) ask the run to
// checkpoint and stop (app/run.cpp: at the next clock rebase, or at once after a grace).
#pragma once
#include <chrono>
#include <csignal>
#include <optional>
#include <string>

#include "core/world.hpp"

namespace chute {

// A stalled run: exit status 3 (a broken invariant), after a checkpoint.
struct StallError : InvariantError {
  using InvariantError::InvariantError;
};

// A run stopped by SIGTERM or SIGUSR1 after writing its checkpoint: exit status 4, "resume me".
struct Interrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};
inline constexpr int kExitInterrupted = 4;

class StallWatch {
 public:
  StallWatch(double window, double rate) : window_(window), rate_(rate) {}
  // The stall's message, or nothing; `events` and `t` are the engine's, n its grain count.
  std::optional<std::string> check(long long events, double t, int n);

 private:
  using Clock = std::chrono::steady_clock;
  double window_, rate_;
  Clock::time_point wall0_ = Clock::now();
  double t0_ = -1.0;
  long long events0_ = 0;
};

// Installs the SIGTERM / SIGUSR1 handlers; stop_requested() is then true once one arrived.
void catch_stop_signals();
bool stop_requested();

}  // namespace chute
