#pragma once
// Roadmap planners: stepwise and interruptible (solve over step()), with learning and query apart (§3.1.2).
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "planner/budget.hpp"
#include "planner/roadmap.hpp"
#include "planner/space.hpp"

namespace porter::planner {

struct PlannerOptions {
  /// Visibility PRM: stop learning after this many consecutive samples that added nothing; the fraction of the
  /// free space the roadmap sees is then about 1 - 1/maxFailures (Siméon et al. 2000).
  int maxFailures = 60;
  int maxNodes = 5000;          ///< hard cap on roadmap nodes
  /// Local paths are only tried between configurations closer than this (the space's distance): longer ones are
  /// rarely valid and cost the most to check.
  double maxConnectDistance = std::numeric_limits<double>::infinity();
  int neighbours = 10;          ///< basic PRM: nearest nodes tried for each new node
  double rrtStep = 0.5;         ///< RRT-Connect: extension step, in the space's distance
  int queryNeighbours = 12;     ///< nearest roadmap nodes tried when connecting a query configuration
  int maxQueryIterations = 20000;  ///< learning steps a query may add before it gives up
  int maxQueryNodes = 2000;        ///< nodes a query may add beyond maxNodes while it learns more
  /// Seconds a query may take; 0: only the counts above bound it. Planners that have no counts of their own
  /// (the OMPL plugin's) use it instead of their count budgets; Porter's own are kept learning by PathPlanning.
  double timeLimit = 0;
};

struct PlannerStats {
  long iterations = 0;
  int consecutiveFailures = 0;
  std::uint64_t collisionChecks = 0;
};

struct QueryResult {
  bool success = false;
  std::string reason;              ///< why it failed
  std::vector<VecX> waypoints;     ///< start, roadmap nodes..., goal
  std::vector<int> nodes;          ///< the roadmap nodes of the path (for failure recovery)
  std::vector<LocalPathPtr> segments;  ///< the edges' local paths, waypoints[i] to waypoints[i + 1]
};

class Planner {
public:
  Planner(Space& space, std::uint64_t seed, PlannerOptions options);
  virtual ~Planner() = default;

  virtual std::string name() const = 0;
  /// One learning iteration; false once learning has converged (nothing more to do).
  virtual bool step() = 0;

  /// Learns until converged or stop() is true. progress(fraction in [0,1]) is called after each step.
  /// Called again after setOptions raised maxFailures or maxNodes, it goes on from where it stopped.
  void learn(const StopFn& stop = nullptr, const std::function<void(double)>& progress = nullptr);
  /// Learning progress in [0, 1].
  virtual double progress() const;
  /// Connects start and goal to the roadmap and searches it (A*); learns more while they are not connected.
  virtual QueryResult query(const VecX& start, const VecX& goal, const StopFn& stop = nullptr);

  /// Seeds the roadmap with a chain of configurations (a guide path): each valid one becomes a Guide node,
  /// linked to the previous ones it can reach.
  void seed(const std::vector<VecX>& chain);

  Roadmap& roadmap() { return roadmap_; }
  const Roadmap& roadmap() const { return roadmap_; }
  /// Takes a roadmap (a loaded one): its edges without a local path are steered (built when first used).
  void setRoadmap(Roadmap r);
  const PlannerStats& stats() const { return stats_; }
  Space& space() { return space_; }
  const PlannerOptions& options() const { return options_; }
  /// Anytime planning: new caps (larger ones let learning and queries go on where they stopped).
  void setOptions(const PlannerOptions& o) { options_ = o; }

protected:
  /// Which ways the local paths between a and b are valid.
  struct Link {
    bool forward = false;   ///< a to b
    bool backward = false;  ///< b to a
    LocalPathPtr there;     ///< the local path a to b (steered when a and b are within maxConnectDistance)
    LocalPathPtr back;      ///< b to a, when checked apart (a space that is not symmetric)
    bool any() const { return forward || backward; }
  };
  /// Tests the local path a→b, and b→a when the space is not symmetric (only within maxConnectDistance when
  /// capped).
  Link probe(const VecX& a, const VecX& b, bool capped = true);
  /// Adds the edges of a link probed from node a's configuration to node b's; the edges keep its local paths.
  void addLink(int a, int b, const Link& link);
  /// Indices of roadmap nodes sorted by distance to q (the first `k`; all when k < 0).
  std::vector<int> nearest(const VecX& q, int k) const;
  /// Draws samples until a valid one (bounded); false when none was found.
  bool sampleValid(VecX& q, int attempts = 1000);
  /// The start of a roadmap planner's step: counts the iteration, stops at the node cap, draws a valid sample.
  enum class Draw { Capped, Failed, Sample };
  Draw drawSample(VecX& q);

  Space& space_;
  Rng rng_;
  PlannerOptions options_;
  Roadmap roadmap_;
  PlannerStats stats_;
  /// Node cap of the current phase: maxNodes while learning, more while a query learns on.
  int nodeCap() const { return options_.maxNodes + (querying_ ? options_.maxQueryNodes : 0); }
  bool querying_ = false;
};

/// Creates a planner by name: "visprm" (default of the paper), "prm", "rrtconnect", or a plugin's name.
std::unique_ptr<Planner> makePlanner(const std::string& name, Space& space, std::uint64_t seed,
                                     const PlannerOptions& options = {});
/// Names of every registered planner.
std::vector<std::string> plannerNames();

using PlannerFactory = std::function<std::unique_ptr<Planner>(Space&, std::uint64_t, const PlannerOptions&)>;
/// Registers a planner (plugins call this); a name already taken is replaced.
void registerPlanner(const std::string& name, PlannerFactory factory);

}  // namespace porter::planner
