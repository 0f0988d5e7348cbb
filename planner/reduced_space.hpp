#pragma once
// The reduced cooperative system as a planning Space (§5.1), a facade over its parts: the guided sampler, the
// configuration validator (constraints, collisions of the object's real shape and every locomotion bound, the
// extra filter), the motion validator (the composite local path checked at the scene's resolution) and the
// composite steering method, with the caches around them and a profiler observing them.
#include <memory>
#include <string>
#include <vector>

#include "core/collision_world.hpp"
#include "planner/cache_generation.hpp"
#include "planner/caching_configuration_validator.hpp"
#include "planner/caching_motion_validator.hpp"
#include "planner/caching_steering.hpp"
#include "planner/composite_steering.hpp"
#include "planner/cooperative_space.hpp"
#include "planner/guided_sampler.hpp"
#include "planner/reduced_configuration_validator.hpp"
#include "planner/reduced_motion_validator.hpp"
#include "planner/space.hpp"
#include "planner/validity_profiler.hpp"

namespace porter::planner {

class ReducedSpace final : public Space {
public:
  /// scene: with assets loaded; owns its collision world (built from the scene).
  explicit ReducedSpace(const Scene& scene);
  ReducedSpace(const ReducedSpace&) = delete;
  ReducedSpace& operator=(const ReducedSpace&) = delete;

  int dimension() const override { return sys_.dimension(); }
  VecX sample(Rng& rng) override { return sampler_.sample(rng); }
  bool isValid(const VecX& q) override;
  double distance(const VecX& a, const VecX& b) const override { return sys_.distance(a, b); }
  /// A CompositeLocalPath (built when first used); the same object again while it stays in the steering cache.
  LocalPathPtr steer(const VecX& a, const VecX& b) const override;
  using Space::checkMotion;
  bool checkMotion(const LocalPath& path) override { return checkMotionAt(path, 0); }
  bool symmetric() const override { return !sys_.hasForwardOnlyBodies(); }
  std::uint64_t collisionChecks() const override { return world_->checkCount(); }

  const ReducedSystem& system() const { return sys_; }
  const CooperativeSpace& cooperative() const { return coop_; }
  CollisionWorld& world() { return *world_; }
  /// Configurations that samples are drawn around (half of them): a guide path through the narrow passages.
  void setGuide(std::vector<VecX> guide) { sampler_.setGuide(std::move(guide)); }
  const std::vector<VecX>& guide() const { return sampler_.guide(); }
  /// Installs (or, empty, removes) the extra validity test; the caches forget.
  void setFilter(ConfigurationFilter filter);
  bool hasFilter() const { return configurations_.hasFilter(); }
  /// ReducedMotionValidator::setFilterStep; the caches forget.
  void setFilterStep(double metres);
  double filterStep() const { return motions_.filterStep(); }
  /// Configurations the filter was asked about, and how many it refused.
  std::uint64_t filterChecks() const { return configurations_.filterChecks(); }
  std::uint64_t filterRejections() const { return configurations_.filterRejections(); }
  const ValidityProfile& profile() const { return profiler_.profile(); }
  void resetProfile() { profiler_.reset(); }
  /// Why q is invalid, in words (empty when valid); for reports and the studio.
  std::string whyInvalid(const VecX& q) { return configurations_.whyInvalid(q); }
  /// ReducedMotionValidator::resolutionSteps.
  int resolutionSteps(double length, double step = 0) const { return motions_.resolutionSteps(length, step); }
  /// checkMotion at a coarser step than the scene's (a search that verifies its answer at the full resolution).
  bool checkMotionAt(const LocalPath& path, double step);
  /// The local path from a to b, steered for this check alone (its answer may come from the cache, which needs no
  /// path; the guide search asks of many steps once).
  bool checkMotionAt(const VecX& a, const VecX& b, double step) { return checkMotionAt(CompositeLocalPath(sys_, a, b), step); }
  bool checkMotion(const VecX& a, const VecX& b) { return checkMotionAt(a, b, 0); }

private:
  const Scene& scene_;
  ReducedSystem sys_;
  CooperativeSpace coop_;
  std::unique_ptr<CollisionWorld> world_;
  mutable ValidityProfiler profiler_;  // observes steering (const) too
  GuidedSampler sampler_;
  CompositeSteering steering_;
  CachingSteering cachedSteering_;
  CacheGeneration generation_;
  ReducedConfigurationValidator configurations_;
  CachingConfigurationValidator cachedConfigurations_;
  ReducedMotionValidator motions_;
  CachingMotionValidator cachedMotions_;
};

}  // namespace porter::planner
