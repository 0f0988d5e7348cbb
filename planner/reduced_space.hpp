#pragma once
// The reduced cooperative system as a planning Space (§5.1): samples from the cooperative space, validity by
// collision of the object's real shape and every locomotion bound (against the environment, against each other
// and the object) plus the cooperative constraints, local paths by the composite steering method checked at the
// scene's resolution. Every collision query is counted.
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "core/collision_world.hpp"
#include "planner/composite_local_path.hpp"
#include "planner/cooperative_space.hpp"
#include "planner/space.hpp"

namespace porter::planner {

namespace magic {
/// Share of samples drawn around the guide path, and their spread (metres, radians).
constexpr double kGuideShare = 0.5;
constexpr double kGuideSpread = 0.15;
constexpr double kGuideYawSpread = 0.15;
/// Slots (powers of two) of the direct-mapped caches of configuration and local-path validity: the guide search
/// checks a step lazily then at full resolution, and the roadmap checks the guide's steps again.
constexpr int kPointCacheBits = 15;
constexpr int kMotionCacheBits = 13;
constexpr int kPathCacheBits = 8;
/// One call in this many of each timed place reads the clock (ValidityProfile's seconds are estimates).
constexpr unsigned kTimedSample = 8;
}  // namespace magic

/// An extra validity test of a reduced configuration, applied after the cooperative constraints and before any
/// collision query, at every configuration isValid and checkMotion look at. Stage II installs one that asks its
/// arm IK whether every grasp closes (animation/grasp_feasibility.hpp); the planner itself knows nothing of it.
/// It must answer from the configuration alone: answers are cached until setFilter or the world changes.
using ConfigurationFilter = std::function<bool(const VecX& reducedConfig)>;

/// Where the validity time of a ReducedSpace goes, summed since construction or resetProfile(): how many
/// configurations and local paths were looked at, and the wall time of steering (building composite paths and
/// evaluating them, for edge costs too), of the extra filter, and of collision queries. Reports and benchmarks print it.
struct ValidityProfile {
  std::uint64_t configurations = 0;      ///< isValid calls
  std::uint64_t motions = 0;             ///< checkMotion / checkMotionAt calls
  std::uint64_t motionsRejected = 0;
  std::uint64_t motionPoints = 0;        ///< configurations examined on local paths
  std::uint64_t collisionTests = 0;      ///< configurations given to the collision world
  std::uint64_t collisionRejections = 0;
  std::uint64_t filterTests = 0, filterRejections = 0;
  std::uint64_t constraintRejections = 0;  ///< bounds or cooperative constraints
  std::uint64_t middleRejections = 0;      ///< local paths refused at their middle before being built whole
  std::uint64_t pointCacheHits = 0;        ///< configurations answered from the cache (no query made)
  std::uint64_t motionCacheHits = 0;       ///< local paths answered from the cache
  /// Estimated from one call in magic::kTimedSample of each place.
  double steerSeconds = 0, collisionSeconds = 0, filterSeconds = 0;
};

class ReducedSpace final : public Space {
public:
  /// scene: with assets loaded; owns its collision world (built from the scene).
  explicit ReducedSpace(const Scene& scene);

  int dimension() const override { return sys_.dimension(); }
  VecX sample(Rng& rng) override;
  bool isValid(const VecX& q) override;
  double distance(const VecX& a, const VecX& b) const override { return sys_.distance(a, b); }
  /// A CompositeLocalPath (built when first used); the same object again while it stays in a small cache.
  LocalPathPtr steer(const VecX& a, const VecX& b) const override;
  using Space::checkMotion;
  bool checkMotion(const LocalPath& path) override;
  bool symmetric() const override { return !sys_.hasForwardOnlyBodies(); }
  std::uint64_t collisionChecks() const override { return world_->checkCount(); }

  const ReducedSystem& system() const { return sys_; }
  const CooperativeSpace& cooperative() const { return coop_; }
  CollisionWorld& world() { return *world_; }
  /// Configurations that samples are drawn around (half of them): a guide path through the narrow passages.
  void setGuide(std::vector<VecX> guide) { guide_ = std::move(guide); }
  const std::vector<VecX>& guide() const { return guide_; }
  /// Installs (or, empty, removes) the extra validity test.
  void setFilter(ConfigurationFilter filter) {
    filter_ = std::move(filter);
    clearCaches();
  }
  bool hasFilter() const { return static_cast<bool>(filter_); }
  /// Along a local path the filter is asked at points this far apart (metres of the path; 0: at every point
  /// the collision check looks at). Its ends are nodes, asked already. Stage II's grasp filter changes slowly
  /// along a path and costs ten times a collision query.
  void setFilterStep(double metres) {
    filterStep_ = metres;
    clearCaches();
  }
  double filterStep() const { return filterStep_; }
  /// Configurations the filter was asked about, and how many it refused.
  std::uint64_t filterChecks() const { return filterChecks_; }
  std::uint64_t filterRejections() const { return filterRejections_; }
  const ValidityProfile& profile() const { return profile_; }
  void resetProfile() { profile_ = ValidityProfile{}; }
  /// Why q is invalid, in words (empty when valid); for reports and the studio.
  std::string whyInvalid(const VecX& q);
  /// Number of intervals a local path of this length is cut into, its points i/n (0 < i < n) checked (step:
  /// metres between them; 0: the scene's collision step). Even, so that the middle is one of them.
  int resolutionSteps(double length, double step = 0) const;
  /// checkMotion at a coarser step than the scene's (a search that verifies its answer at the full resolution).
  bool checkMotionAt(const LocalPath& path, double step);
  bool checkMotionAt(const VecX& a, const VecX& b, double step) { return checkMotionAt(*steer(a, b), step); }

private:
  /// Validity of one configuration, remembered while the world and the filter stay as they are.
  struct PointSlot {
    std::uint64_t hash = 0;
    VecX q;
    bool collisionFree = false;             ///< bounds, constraints and collisions
    bool filterKnown = false, filterOk = false;
  };
  struct MotionSlot {
    std::uint64_t hash = 0;
    VecX a, b;
    double step = -1;
    bool valid = false;
  };
  void clearCaches();
  void syncCaches();
  /// Bounds, cooperative constraints, collisions then the filter (the cheapest test that rejects most first).
  bool configurationValid(const VecX& q, bool withFilter = true);
  bool collisionFree(const VecX& q);
  bool collisionFreeUntimed(const VecX& q);
  bool motionValid(const CompositeLocalPath& path, double step);
  /// The middle of the local path for the object and the bodies that aren't mannequins only, against their
  /// cooperative constraints: false when one of them breaks there (then the path is invalid).
  bool middleHolds(const VecX& a, const VecX& b) const;
  bool passesFilter(const VecX& q);

  const Scene& scene_;
  ReducedSystem sys_;
  CooperativeSpace coop_;
  std::unique_ptr<CollisionWorld> world_;
  /// Local paths steered lately, by (start, end): the guide search checks a step lazily then at full
  /// resolution, and building one (a Bezier's arc-length table) costs microseconds.
  struct PathSlot {
    std::uint64_t hash = 0;
    std::shared_ptr<const CompositeLocalPath> path;
  };
  mutable std::vector<PathSlot> paths_;
  std::vector<VecX> guide_;
  ConfigurationFilter filter_;
  double filterStep_ = 0;
  std::uint64_t filterChecks_ = 0, filterRejections_ = 0;
  mutable ValidityProfile profile_;  // pathLength and interpolate (const) time their steering too
  mutable std::uint32_t tickets_[8] = {};  // calls of each timed place (the Timed scopes in reduced_space.cpp)
  std::vector<PointSlot> pointCache_;
  std::vector<MotionSlot> motionCache_;
  std::uint64_t cacheRevision_ = 0;
  bool hasMixedCarriers_ = false;  // mannequins and other characters together (middleHolds pays off)
  std::vector<GroupId> bodies_;  ///< the object's group, then the locomotion bounds' (no allocation per query)
};

}  // namespace porter::planner
