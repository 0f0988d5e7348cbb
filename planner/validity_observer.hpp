#pragma once
// What the validity pieces of a space report as they work: counts of what they looked at and decided, and the
// entry and exit of their costly places. ValidityProfiler sums them; nothing in the answers depends on it.
#include <cstdint>

namespace porter::planner {

enum class ValidityEvent {
  Configuration,         ///< a configuration asked of the space
  ConstraintRejection,   ///< outside the bounds or the cooperative constraints
  CollisionTest,         ///< a configuration given to the collision world
  CollisionRejection,
  FilterTest,
  FilterRejection,
  Motion,                ///< a local path asked of the space
  MotionRejection,
  MotionPoint,           ///< a configuration examined on a local path
  MiddleRejection,       ///< a local path refused at its middle before being built whole
  PointCacheHit,         ///< a configuration answered from a cache
  MotionCacheHit,        ///< a local path answered from a cache
};

/// The places whose time is observed: collision queries, the filter, and steering (a path asked for, the
/// middle of one, one built whole, a point evaluated on one while it is checked).
enum class ValidityWork { Collision, Filter, Steer, Middle, Build, Evaluate };
constexpr int kValidityWorkPlaces = 6;

class ValidityObserver {
public:
  virtual ~ValidityObserver() = default;
  virtual void event(ValidityEvent e) = 0;
  /// Work at `place` starts; the returned token goes back to leave() when it ends (0: not timed).
  virtual std::int64_t enter(ValidityWork place) = 0;
  virtual void leave(ValidityWork place, std::int64_t token) = 0;
};

/// Tells an observer (when there is one) that its scope's work starts, and when it ends.
class ObservedWork {
public:
  ObservedWork(ValidityObserver* o, ValidityWork place) : o_(o), place_(place), token_(o ? o->enter(place) : 0) {}
  ~ObservedWork() {
    if (o_) o_->leave(place_, token_);
  }
  ObservedWork(const ObservedWork&) = delete;
  ObservedWork& operator=(const ObservedWork&) = delete;

private:
  ValidityObserver* o_;
  ValidityWork place_;
  std::int64_t token_;
};

inline void notify(ValidityObserver* o, ValidityEvent e) {
  if (o) o->event(e);
}

}  // namespace porter::planner
