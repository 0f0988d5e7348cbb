#pragma once
// A local path of a planning space: what its steering method built from one configuration to another (hpp-core's
// path objects). Whoever needs it again keeps it (a roadmap edge, a segment of a Path), so that it is steered
// once and every later length and point comes from the same object.
#include <memory>

#include "core/math.hpp"

namespace porter::planner {

class LocalPath;
using LocalPathPtr = std::shared_ptr<const LocalPath>;

class LocalPath {
public:
  virtual ~LocalPath() = default;

  /// Length in the space's path length (the roadmap's edge cost); the space's distance is a lower bound of it.
  virtual double length() const = 0;
  /// Configuration at fraction t in [0, 1] of the path (clamped): eval(0) = start(), eval(1) = end().
  virtual VecX eval(double t) const = 0;
  /// The steering method's path from end() to start(). In a symmetric space it is this curve traversed the other
  /// way; for a forward-only walker it is another curve.
  virtual LocalPathPtr reversed() const = 0;

  const VecX& start() const { return start_; }
  const VecX& end() const { return end_; }

  /// Set by a motion validator that found the whole path valid at its resolution (the path's validity interval
  /// is then [0, 1]); it says what was checked then, not what holds after the world or the filter changed.
  bool validated() const { return validated_; }
  void setValidated(bool v) const { validated_ = v; }

protected:
  LocalPath(VecX start, VecX end) : start_(std::move(start)), end_(std::move(end)) {}

private:
  VecX start_, end_;
  mutable bool validated_ = false;
};

}  // namespace porter::planner
