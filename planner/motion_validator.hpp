#pragma once
// Whether a local path is valid (OMPL's motion validator role).
#include "planner/local_path.hpp"

namespace porter::planner {

class MotionValidator {
public:
  virtual ~MotionValidator() = default;
  /// Whether `path` is valid, its ends assumed valid; its points checked `step` metres apart (0: the space's
  /// resolution). A path found valid at the space's resolution is marked validated.
  virtual bool checkMotion(const LocalPath& path, double step = 0) = 0;
};

}  // namespace porter::planner
