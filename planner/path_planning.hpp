#pragma once
// Stage I as one object the command line and the studio both drive (§5.1, COMPUTEPATH and SAMPLING of
// Algorithm 3): learn the roadmap (or load it), query, smooth by shortcuts, time-parameterise. It keeps the space
// and the roadmap alive so that failure recovery (§5.4) can remove an edge and search again.
#include <memory>
#include <string>

#include "planner/budget.hpp"
#include "planner/guide_path.hpp"
#include "planner/path.hpp"
#include "planner/path_failure.hpp"
#include "planner/planner.hpp"
#include "planner/reduced_space.hpp"

namespace porter::planner {

namespace magic {
/// Failure recovery: a new guide keeps the object this far (m) from where tuning failed...
constexpr double kAvoidRadius = 0.6;
/// ...unless the place is this close (m) to the object's start or goal, which no path can avoid.
constexpr double kAvoidKeepClear = 1.0;
/// Anytime planning: each round after the first multiplies the roadmap's caps (nodes, query steps, failures)
/// and the guide's lattice expansions by this.
constexpr int kAnytimeGrowth = 2;
/// Share of the time left that a guide search may take (the roadmap learns and queries in the rest).
constexpr double kGuideBudgetShare = 0.5;
/// Anytime rounds at most (the time limit normally ends them first).
constexpr int kAnytimeMaxRounds = 12;
}  // namespace magic

struct PathPlanningOptions {
  std::string planner;          ///< empty: the scene's
  std::uint64_t seed = 0;       ///< 0: the scene's
  std::string roadmapFile;      ///< load from here when it exists and fits, save there after learning
  int shortcutIterations = 60;
  PlannerOptions plannerOptions = defaultPlannerOptions();
  /// Extra validity test of every configuration (ReducedSpace::setFilter); empty: none.
  ConfigurationFilter configurationFilter;
  /// Metres between the points of a local path the filter is asked at (ReducedSpace::setFilterStep); 0: all.
  double filterStep = 0;
  /// Seconds stage I may take: learning and the first query together, each later query (replanning) again.
  /// While the query is not answered and time remains, learning goes on with growing caps (anytime).
  /// 0: the scene's parameters.time_limit; < 0: no limit and no anytime rounds (the fixed caps alone).
  double timeLimit = 0;
  /// Shown the progress about every progressInterval seconds while stage I works (and once at the end).
  ProgressObserver progress;
  double progressInterval = 1.0;
  static PlannerOptions defaultPlannerOptions();
};

struct PathPlanningTimes {
  double learn = 0, path = 0, trajectory = 0;  ///< seconds
  double guide = 0;        ///< seconds of learn (and of path, after a failure) spent on the lattice guide
  int guideExpansions = 0;  ///< lattice states the guide searches expanded
  int anytimeRounds = 0;    ///< rounds of learning with larger caps after the first query failed
};

class PathPlanning {
public:
  /// scene: with assets loaded; kept by reference.
  PathPlanning(const Scene& scene, PathPlanningOptions options);

  /// Learns the roadmap (or loads options.roadmapFile). progress in [0, 1].
  void learn(const StopFn& stop = nullptr, const std::function<void(double)>& progress = nullptr);
  /// COMPUTEPATH: query start to goal on the roadmap, then shortcut. False with reason() when there is none.
  bool computePath(const StopFn& stop = nullptr);
  /// SAMPLING at the scene's v_max, a_max and the given frame rate (0: the scene's).
  const Trajectory& sample(double fps = 0);
  /// Failure recovery: removes the roadmap edge under local path `segment` of the raw path (the one
  /// computePath found before smoothing, whose waypoints are roadmap nodes). False when there is none.
  bool removeEdgeOfSegment(int segment);
  /// Failure recovery, second resort: records where the object is in reduced configuration q when tuning failed
  /// there. When it failed within magic::kAvoidRadius of there before, the place is marked to keep away from
  /// (except near the start and the goal): the roadmap's edges at nodes that near go, and no new node or local
  /// path comes that near. Returns the number of edges removed. When a query finds no path after an edge was
  /// removed or a place marked, a new guide (keeping away from the marked places) seeds the roadmap and the query
  /// runs again: the roadmap may not know the other way round, or have lost its one way through a door.
  int avoid(const VecX& q);
  /// The raw-path segment whose local path contains arc length `s` of the smoothed path (approximately: the
  /// segment nearest to that configuration).
  int rawSegmentAt(const VecX& q) const;

  const std::string& reason() const { return reason_; }
  /// Why the last computePath() found no path (kind None after one that did).
  const PathFailure& failure() const { return failure_; }
  const Path& rawPath() const { return raw_; }
  const Path& path() const { return smooth_; }
  const Trajectory& trajectory() const { return trajectory_; }
  const PathPlanningTimes& times() const { return times_; }
  bool roadmapLoaded() const { return loaded_; }
  std::uint64_t seed() const { return seed_; }
  const std::string& plannerName() const { return plannerName_; }
  /// Fingerprint of the scene and planner that a saved roadmap must match.
  RoadmapFingerprint fingerprint() const;

  ReducedSpace& space() { return *space_; }
  /// Installs PathPlanningOptions::configurationFilter and filterStep after construction (a filter that shares
  /// this planner's collision world); before learning.
  void setConfigurationFilter(ConfigurationFilter filter, double filterStep);
  Planner& planner() { return *planner_; }
  const Roadmap& roadmap() const { return planner_->roadmap(); }
  const GuidePath& guide() const { return guide_; }
  std::uint64_t collisionChecks() const { return space_->collisionChecks(); }
  /// The time limit in force (seconds; 0: none).
  double timeLimit() const { return budget_.limit(); }
  /// What stage I has done so far (what the progress observer is shown).
  PlanningProgress progress() const;

private:
  const Scene& scene_;
  PathPlanningOptions options_;
  std::uint64_t seed_;
  std::string plannerName_;
  std::unique_ptr<ReducedSpace> space_;
  std::unique_ptr<Planner> planner_;
  Path raw_, smooth_;
  std::vector<int> rawNodes_;
  Trajectory trajectory_;
  GuidePath guide_;
  PathPlanningTimes times_;
  std::string reason_;
  PathFailure failure_;
  bool loaded_ = false;
  Rng smoothRng_;
  std::vector<Vec3> failures_;  // where tuning failed, in order
  std::vector<Vec3> avoided_;   // places of a repeated failure: no way through them
  bool changedSinceGuide_ = false;  // an edge removed or a place marked since the guide was last computed
  Budget budget_;
  ProgressThrottle throttle_;
  std::string phase_;
  bool budgetFresh_ = false;  // learn() started the clock; the first query goes on with it
  StopFn guarded(const StopFn& stop);
  /// stop, or half of the time left has passed (a guide search's share of the budget).
  StopFn guideStop(const StopFn& stop) const;
  bool reguide(const StopFn& stop);
  /// Anytime: another round of learning with larger caps (and a larger guide when it missed the goal).
  void growRound(const VecX& goal, const StopFn& stop);
  /// Why the query failed, with how far it got (components, the gap between start's and goal's).
  std::string describeFailure(const std::string& queryReason, const StopFn& userStop) const;
};

}  // namespace porter::planner
