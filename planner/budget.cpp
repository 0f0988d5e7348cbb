#include "planner/budget.hpp"

namespace porter::planner {

namespace {

double secondsBetween(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

}  // namespace

Budget::Budget(double seconds, StopFn userStop)
    : limit_(seconds > 0 ? seconds : 0), user_(std::move(userStop)), start_(std::chrono::steady_clock::now()) {}

void Budget::restart() { start_ = std::chrono::steady_clock::now(); }

double Budget::elapsed() const { return secondsBetween(start_, std::chrono::steady_clock::now()); }

bool Budget::expired() const { return limit_ > 0 && elapsed() >= limit_; }

ProgressThrottle::ProgressThrottle(ProgressObserver observer, double interval)
    : observer_(std::move(observer)), interval_(interval), last_(std::chrono::steady_clock::now()) {}

void ProgressThrottle::poll(const std::function<PlanningProgress()>& fill, bool force) {
  if (!observer_) return;
  const auto now = std::chrono::steady_clock::now();
  if (!force && secondsBetween(last_, now) < interval_) return;
  last_ = now;
  observer_(fill());
}

}  // namespace porter::planner
