#pragma once
// A planning budget: a wall-clock limit plus the caller's own stop (Cancel), seen by every stage I loop as one
// stop function, and the progress an observer is shown while the work goes on (the command line prints it about
// once a second, the studio's planning panel shows it).
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>

namespace porter::planner {

/// Returns true when the caller wants the work to stop (cancel button, time budget).
using StopFn = std::function<bool()>;

/// What stage I has done so far; every field is a count since the budget started, or a state.
struct PlanningProgress {
  double elapsed = 0;          ///< seconds since the budget started
  double limit = 0;            ///< seconds allowed; 0: no limit
  std::string phase;           ///< "guide", "learn", "query"
  int round = 0;               ///< anytime rounds after the first (each with larger caps)
  int nodes = 0;               ///< roadmap nodes
  int components = 0;          ///< connected components of the roadmap
  std::uint64_t collisionChecks = 0;
  int guideExpansions = 0;     ///< lattice states the guide searches expanded
};

using ProgressObserver = std::function<void(const PlanningProgress&)>;

class Budget {
public:
  /// seconds <= 0: no time limit (only the caller's stop ends the work).
  explicit Budget(double seconds = 0, StopFn userStop = nullptr);

  /// Starts the clock again (the same limit from now).
  void restart();
  double elapsed() const;
  double limit() const { return limit_; }
  /// True once the time limit has passed.
  bool expired() const;
  /// True when the caller asked to stop.
  bool cancelled() const { return user_ && user_(); }
  bool stop() const { return cancelled() || expired(); }

private:
  double limit_;
  StopFn user_;
  std::chrono::steady_clock::time_point start_;
};

/// Calls an observer at most once per `interval` seconds of wall time (and once more on demand).
class ProgressThrottle {
public:
  ProgressThrottle(ProgressObserver observer, double interval);
  /// Asks `fill` for the progress and shows it when the interval has passed since the last time (or `force`).
  void poll(const std::function<PlanningProgress()>& fill, bool force = false);

private:
  ProgressObserver observer_;
  double interval_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace porter::planner
