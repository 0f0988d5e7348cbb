#pragma once
// Whether one configuration is valid (OMPL's state validity checker role).
#include "core/math.hpp"

namespace porter::planner {

class ConfigurationValidator {
public:
  virtual ~ConfigurationValidator() = default;
  /// Every test; `withFilter` false leaves out the extra filter (a motion validator asks it at some points only).
  virtual bool isValid(const VecX& q, bool withFilter = true) = 0;
};

/// A validator in three stages, cheapest first: what CachingConfigurationValidator remembers the answers of.
class StagedConfigurationValidator : public ConfigurationValidator {
public:
  /// Bounds and constraints: cheap geometry, no collision query.
  virtual bool withinConstraints(const VecX& q) = 0;
  /// Collision-free (of a configuration within the constraints).
  virtual bool collisionFree(const VecX& q) = 0;
  /// The extra filter (true when there is none).
  virtual bool passesFilter(const VecX& q) = 0;

  bool isValid(const VecX& q, bool withFilter = true) override {
    return withinConstraints(q) && collisionFree(q) && (!withFilter || passesFilter(q));
  }
};

}  // namespace porter::planner
