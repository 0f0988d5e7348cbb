// Plugin "ompl_planners": OMPL's geometric planners as Porter planners ("ompl:RRTConnect", ...). Each plans the
// Space it is given through Porter's sampler, validity checker and steering (ompl_space.hpp), so a benchmark
// compares them with Porter's own planners on the same collision checks.
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/SPARS.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <mutex>

#include "plugins/host/plugin_api.hpp"
#include "plugins/ompl_planners/ompl_space.hpp"

namespace porter::plugins::ompl_planners {

namespace og = ompl::geometric;

namespace magic {
/// A query gives up after this many collision checks per allowed query iteration (PlannerOptions::
/// maxQueryIterations): OMPL's planners have no iteration count of their own, and checks are what costs.
constexpr std::uint64_t kChecksPerQueryIteration = 50;
/// ... or after this many samples per allowed iteration: configurations that the validity caches or the
/// constraint tests reject cost no collision check, so checks alone might never run out (a query on columns ran
/// for minutes).
constexpr std::uint64_t kSamplesPerQueryIteration = 10;
/// A goal is reached within this distance of the Space's metric (OMPL's goal threshold).
constexpr double kGoalThreshold = 1e-9;
/// PRM and SPARS: roadmap samples added between two looks for a solution (both in the solving thread).
constexpr unsigned kRoundSamples = 32;
}  // namespace magic

/// OMPL seeds every RNG it makes from one process-wide generator, in the order they are made. Each query reseeds
/// it from the planner's own stream and makes all of its OMPL objects under this lock, so that a query's random
/// choices depend on Porter's seed only (not on what ran before it, or beside it in another thread).
std::mutex& omplLock() {
  static std::mutex m;
  return m;
}

void seedOmpl(std::uint32_t seed) {
  // OMPL reports re-seeding after its first numbers as an error, though it does re-seed: keep that quiet.
  const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(seed == 0 ? 1 : seed);
  ompl::msg::setLogLevel(level);
}

const ob::PlannerTerminationCondition kAlreadyDone([] { return true; });

/// OMPL's PRM grows its roadmap on timers (twice as long growing as expanding) while a second thread looks for a
/// solution every millisecond: how far it got when it stopped depends on the machine. This one takes the same
/// steps by counts (2:1) and looks for the solution itself before each round.
class CountedPRM final : public og::PRM {
public:
  using og::PRM::PRM;
  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
    // PRM's own solve with a condition that already holds adds the start and goal milestones, nothing else.
    const ob::PlannerStatus first = og::PRM::solve(kAlreadyDone);
    if (first == ob::PlannerStatus::INVALID_START || first == ob::PlannerStatus::INVALID_GOAL ||
        first == ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE)
      return first;
    pdef_->clearSolutionPaths();
    ob::PathPtr solution;
    for (;;) {  // the start and goal milestones may already be connected
      maybeConstructSolution(startM_, goalM_, solution);
      if (solution) {
        pdef_->addSolutionPath(solution, false, -1.0, getName());
        return ob::PlannerStatus::EXACT_SOLUTION;
      }
      if (ptc) return ob::PlannerStatus::TIMEOUT;
      const unsigned long target = milestoneCount() + magic::kRoundSamples;
      growRoadmap(ob::PlannerTerminationCondition([&] { return ptc() || milestoneCount() >= target; }));
      unsigned bounces = 0;
      expandRoadmap(ob::PlannerTerminationCondition([&] { return ptc() || ++bounces > magic::kRoundSamples / 2; }));
    }
  }
};

/// SPARS likewise: its spanner grows in the solving thread by counts, the solution looked for after each round.
class CountedSPARS final : public og::SPARS {
public:
  using og::SPARS::SPARS;
  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
    const ob::PlannerStatus first = og::SPARS::solve(kAlreadyDone);
    if (first == ob::PlannerStatus::INVALID_START || first == ob::PlannerStatus::INVALID_GOAL ||
        first == ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE)
      return first;
    pdef_->clearSolutionPaths();
    ob::PathPtr solution;
    for (;;) {
      if (haveSolution(startM_, goalM_, solution) || solution) {
        pdef_->addSolutionPath(solution, false, -1.0, getName());
        return ob::PlannerStatus::EXACT_SOLUTION;
      }
      if (ptc || reachedFailureLimit()) return ob::PlannerStatus::TIMEOUT;
      unsigned samples = 0;
      constructRoadmap(ob::PlannerTerminationCondition([&] {
        return ptc() || reachedFailureLimit() || ++samples > magic::kRoundSamples;
      }));
    }
  }
};

using Allocator = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&)>;

class OmplPlanner final : public planner::Planner {
public:
  /// directed: the planner checks each motion in the direction its path uses it (RRTConnect's two trees,
  /// KPIECE1's one tree); the others' edges are undirected and are checked both ways on asymmetric spaces.
  OmplPlanner(planner::Space& space, std::uint64_t seed, const planner::PlannerOptions& options, std::string kind,
              Allocator alloc, bool directed)
      : Planner(space, seed, options), kind_(std::move(kind)), alloc_(std::move(alloc)), directed_(directed) {}

  std::string name() const override { return "ompl:" + kind_; }
  /// OMPL's planners learn inside solve(); there is no separate learning phase.
  bool step() override { return false; }
  double progress() const override { return 1.0; }

  planner::QueryResult query(const VecX& start, const VecX& goal, const planner::StopFn& stop) override {
    planner::QueryResult r;
    for (const auto& [q, what] : {std::pair<const VecX*, const char*>{&start, "start"}, {&goal, "goal"}}) {
      if (!space_.isValid(*q)) {
        r.reason = std::string("the ") + what + " configuration is not valid (collision or constraint)";
        return r;
      }
    }
    std::lock_guard omplOnly(omplLock());
    seedOmpl(static_cast<std::uint32_t>(rng_.next() >> 32));
    const ob::SpaceInformationPtr si = makeSpaceInformation(space_, rng_, !directed_);
    auto& adapter = static_cast<SpaceAdapter&>(*si->getStateSpace());
    // The guide path Porter's planners are seeded with (PathPlanning calls seed() on every planner): OMPL's
    // planners get it as their first samples (kept for later queries: a solved query replaces the roadmap).
    std::vector<VecX> guide;
    for (int i = 0; i < roadmap_.numNodes(); ++i)
      if (roadmap_.node(i).kind == planner::NodeKind::Guide) guide.push_back(roadmap_.node(i).q);
    if (!guide.empty()) guide_ = std::move(guide);
    adapter.setFirstSamples(guide_);
    ob::ScopedState<> s(si), g(si);
    adapter.fromVec(start, s.get());
    adapter.fromVec(goal, g.get());
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(s, g, magic::kGoalThreshold);
    ob::PlannerPtr p = alloc_(si);
    // The same step and neighbour counts as Porter's planners, where the OMPL planner has the parameter.
    if (p->params().hasParam("range")) p->params().setParam("range", std::to_string(options_.rrtStep));
    if (p->params().hasParam("max_nearest_neighbors"))
      p->params().setParam("max_nearest_neighbors", std::to_string(options_.neighbours));
    p->setProblemDefinition(pdef);
    p->setup();
    const std::uint64_t c0 = space_.collisionChecks();
    const std::uint64_t budget = magic::kChecksPerQueryIteration * std::max(1, options_.maxQueryIterations);
    const std::uint64_t sampleBudget = magic::kSamplesPerQueryIteration * std::max(1, options_.maxQueryIterations);
    bool outOfBudget = false, outOfSamples = false;
    // With a time limit the planner runs until the caller's stop says the time is up (anytime, like Porter's
    // own); the count budgets bound it only when no time limit is given.
    const bool counted = options_.timeLimit <= 0;
    const ob::PlannerTerminationCondition ptc([&] {
      if (counted && space_.collisionChecks() - c0 > budget) outOfBudget = true;
      if (counted && adapter.samplesDrawn() > sampleBudget) outOfSamples = true;
      return outOfBudget || outOfSamples || (stop && stop());
    });
    const ob::PlannerStatus status = p->solve(ptc);
    stats_.collisionChecks = space_.collisionChecks();
    ob::PlannerData data(si);
    p->getPlannerData(data);
    stats_.iterations = data.numVertices();
    if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->hasExactSolution()) {
      if (stop && stop()) r.reason = "stopped before start and goal were connected";
      else if (outOfBudget)
        r.reason = name() + " found no connection within " + std::to_string(budget) + " collision checks";
      else if (outOfSamples)
        r.reason = name() + " found no connection within " + std::to_string(sampleBudget) + " samples";
      else r.reason = name() + ": " + status.asString();
      return r;
    }
    const auto& path = static_cast<const og::PathGeometric&>(*pdef->getSolutionPath());
    // The path, as a chain of roadmap nodes (what failure recovery removes edges of).
    roadmap_ = planner::Roadmap();
    for (std::size_t i = 0; i < path.getStateCount(); ++i) {
      VecX q = adapter.toVec(path.getState(i));
      if (i == 0) q = start;  // exactly the query's ends, not their copies within the goal threshold
      if (i + 1 == path.getStateCount()) q = goal;
      const int n = roadmap_.addNode(q, i == 0 || i + 1 == path.getStateCount() ? planner::NodeKind::Query
                                                                                  : planner::NodeKind::Guard);
      if (n > 0) {
        const planner::LocalPathPtr local = space_.steer(roadmap_.node(n - 1).q, q);
        // Undirected planners (PRM) may have checked an edge the other way only: such a path is not a path.
        if (!space_.symmetric() && !space_.checkMotion(*local)) {
          r.reason = name() + " returned a local path that is only valid backwards (a forward-only walker)";
          stats_.collisionChecks = space_.collisionChecks();
          return r;
        }
        roadmap_.addEdge(n - 1, n, local, !space_.symmetric());
        r.segments.push_back(local);
      }
      r.waypoints.push_back(q);
      r.nodes.push_back(n);
    }
    stats_.collisionChecks = space_.collisionChecks();
    r.success = true;
    return r;
  }

private:
  std::string kind_;
  Allocator alloc_;
  bool directed_;
  std::vector<VecX> guide_;
};

template <class P>
Allocator allocator() {
  return [](const ob::SpaceInformationPtr& si) { return std::make_shared<P>(si); };
}

void init(PluginHost& host) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);  // OMPL's progress lines would mix with Porter's output
  struct Entry {
    const char* kind;
    Allocator alloc;
    bool directed;
  };
  const std::vector<Entry> planners = {
      {"RRTConnect", allocator<og::RRTConnect>(), true}, {"PRM", allocator<CountedPRM>(), false},
      {"LazyPRM", allocator<og::LazyPRM>(), false},      {"LBKPIECE1", allocator<og::LBKPIECE1>(), false},
      {"KPIECE1", allocator<og::KPIECE1>(), true},       {"BiEST", allocator<og::BiEST>(), false},
      {"SPARS", allocator<CountedSPARS>(), false},
  };
  for (const Entry& e : planners) {
    host.registerPlanner("ompl:" + std::string(e.kind), [e](planner::Space& s, std::uint64_t seed,
                                                          const planner::PlannerOptions& o) {
      return std::make_unique<OmplPlanner>(s, seed, o, e.kind, e.alloc, e.directed);
    });
  }
}

}  // namespace porter::plugins::ompl_planners

PORTER_PLUGIN("ompl_planners", porter::plugins::ompl_planners::init)
