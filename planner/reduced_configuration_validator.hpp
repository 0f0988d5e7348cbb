#pragma once
// Validity of a reduced configuration (§5.1): the bounds and the cooperative constraints, then one collision
// query of the object's real shape and every locomotion bound (against the environment, against each other and
// the object), then the extra filter.
#include <functional>
#include <string>
#include <vector>

#include "core/collision_world.hpp"
#include "planner/configuration_validator.hpp"
#include "planner/cooperative_space.hpp"
#include "planner/validity_observer.hpp"

namespace porter::planner {

/// An extra validity test of a reduced configuration, applied after the cooperative constraints and the collision
/// query, at every configuration isValid and checkMotion look at. Stage II installs one that asks its arm IK
/// whether every grasp closes (animation/grasp_feasibility.hpp); the planner itself knows nothing of it.
/// It must answer from the configuration alone: answers are cached until setFilter or the world changes.
using ConfigurationFilter = std::function<bool(const VecX& reducedConfig)>;

class ReducedConfigurationValidator final : public StagedConfigurationValidator {
public:
  /// Every argument outlives the validator; observer may be null.
  ReducedConfigurationValidator(const Scene& scene, const ReducedSystem& sys, const CooperativeSpace& coop,
                                CollisionWorld& world, ValidityObserver* observer);

  bool withinConstraints(const VecX& q) override;
  bool collisionFree(const VecX& q) override;
  bool passesFilter(const VecX& q) override;

  void setFilter(ConfigurationFilter filter) { filter_ = std::move(filter); }
  bool hasFilter() const { return static_cast<bool>(filter_); }
  /// Configurations the filter was asked about, and how many it refused.
  std::uint64_t filterChecks() const { return filterChecks_; }
  std::uint64_t filterRejections() const { return filterRejections_; }
  /// Why q is invalid, in words (empty when valid); for reports and the studio.
  std::string whyInvalid(const VecX& q);

private:
  const Scene& scene_;
  const ReducedSystem& sys_;
  const CooperativeSpace& coop_;
  CollisionWorld& world_;
  ValidityObserver* observer_;
  ConfigurationFilter filter_;
  std::uint64_t filterChecks_ = 0, filterRejections_ = 0;
  std::vector<GroupId> bodies_;  ///< the object's group, then the locomotion bounds' (no allocation per query)
};

}  // namespace porter::planner
