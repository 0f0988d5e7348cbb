#include "planner/validity_profiler.hpp"

#include <chrono>

namespace porter::planner {

void ValidityProfiler::event(ValidityEvent e) {
  ValidityProfile& p = profile_;
  switch (e) {
    case ValidityEvent::Configuration: ++p.configurations; break;
    case ValidityEvent::ConstraintRejection: ++p.constraintRejections; break;
    case ValidityEvent::CollisionTest: ++p.collisionTests; break;
    case ValidityEvent::CollisionRejection: ++p.collisionRejections; break;
    case ValidityEvent::FilterTest: ++p.filterTests; break;
    case ValidityEvent::FilterRejection: ++p.filterRejections; break;
    case ValidityEvent::Motion: ++p.motions; break;
    case ValidityEvent::MotionRejection: ++p.motionsRejected; break;
    case ValidityEvent::MotionPoint: ++p.motionPoints; break;
    case ValidityEvent::MiddleRejection: ++p.middleRejections; break;
    case ValidityEvent::PointCacheHit: ++p.pointCacheHits; break;
    case ValidityEvent::MotionCacheHit: ++p.motionCacheHits; break;
  }
}

std::int64_t ValidityProfiler::enter(ValidityWork place) {
  if (++tickets_[static_cast<int>(place)] % magic::kTimedSample != 0) return 0;
  // Never 0 when timed: the clock's epoch is far behind.
  return std::chrono::steady_clock::now().time_since_epoch().count() | 1;
}

void ValidityProfiler::leave(ValidityWork place, std::int64_t token) {
  if (token == 0) return;
  const std::chrono::steady_clock::duration d(std::chrono::steady_clock::now().time_since_epoch().count() - token);
  const double seconds = magic::kTimedSample * std::chrono::duration<double>(d).count();
  switch (place) {
    case ValidityWork::Collision: profile_.collisionSeconds += seconds; break;
    case ValidityWork::Filter: profile_.filterSeconds += seconds; break;
    default: profile_.steerSeconds += seconds; break;
  }
}

}  // namespace porter::planner
