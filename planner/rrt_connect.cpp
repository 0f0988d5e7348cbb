// RRT-Connect (Kuffner and LaValle 2000): two trees, from the start and from the goal, grown towards random
// samples and towards each other. A single-query planner: learn() does nothing, query() grows the trees (after
// trying the guide path the roadmap may have been seeded with).
#include <algorithm>

#include "planner/planner.hpp"

namespace porter::planner {

namespace {

class RrtConnect final : public Planner {
public:
  using Planner::Planner;
  std::string name() const override { return "rrtconnect"; }
  bool step() override { return false; }
  double progress() const override { return 1.0; }

  QueryResult query(const VecX& start, const VecX& goal, const StopFn& stop) override {
    QueryResult r;
    if (!space_.isValid(start) || !space_.isValid(goal)) {
      r.reason = std::string("the ") + (space_.isValid(start) ? "goal" : "start") +
                 " configuration is not valid (collision or constraint)";
      return r;
    }
    // A roadmap seeded with a guide path (Planner::seed) is searched first, without learning more: the guide is
    // the one piece of prior knowledge every planner here shares. The trees start afresh when it doesn't connect.
    if (roadmap_.numNodes() > 0) {
      const int budget = options_.maxQueryIterations;
      options_.maxQueryIterations = 0;
      QueryResult seeded = Planner::query(start, goal, stop);
      options_.maxQueryIterations = budget;
      if (seeded.success) return seeded;
    }
    roadmap_ = Roadmap();
    tree_.clear();
    const int s = add(start, 0, -1);
    const int g = add(goal, 1, -1);
    int a = 0;
    for (long it = 0; it < options_.maxQueryIterations; ++it) {
      if (stop && stop()) {
        r.reason = "stopped before start and goal were connected";
        return r;
      }
      ++stats_.iterations;
      const VecX target = space_.sample(rng_);
      const int fresh = extend(a, target);
      // A copy: connect() adds nodes, and a reference into the roadmap's nodes would dangle when they move.
      if (fresh >= 0 && connect(1 - a, VecX(roadmap_.node(fresh).q), fresh)) {
        stats_.collisionChecks = space_.collisionChecks();
        const auto path = roadmap_.shortestPath(s, g);
        r.success = path.has_value();
        if (path) {
          r.nodes = *path;
          for (int n : *path) r.waypoints.push_back(roadmap_.node(n).q);
          r.segments = roadmap_.localPaths(*path);
        }
        return r;
      }
      a = 1 - a;
    }
    r.reason = "RRT-Connect found no connection within " + std::to_string(options_.maxQueryIterations) + " iterations";
    return r;
  }

private:
  /// A node at q; with a parent, joined to it by `fromParent` (the local path from the parent to q).
  int add(const VecX& q, int tree, int parent, LocalPathPtr fromParent = nullptr) {
    const int n = roadmap_.addNode(q, parent < 0 ? NodeKind::Query : NodeKind::Guard);
    tree_.push_back(tree);
    if (parent >= 0) roadmap_.addEdge(parent, n, std::move(fromParent));
    return n;
  }

  /// The local path the tree grows along between its node qn and q (from qn for the start tree, into qn for the
  /// goal tree), checked; nothing when it is invalid.
  LocalPathPtr grow(int tree, const VecX& qn, const VecX& q) {
    LocalPathPtr p = tree == 0 ? space_.steer(qn, q) : space_.steer(q, qn);
    if (!space_.checkMotion(*p)) return nullptr;
    return p;
  }

  int nearestIn(int tree, const VecX& q) const {
    int best = -1;
    double bd = 1e300;
    for (int i = 0; i < roadmap_.numNodes(); ++i) {
      if (tree_[i] != tree) continue;
      const double d = space_.distance(q, roadmap_.node(i).q);
      if (d < bd) bd = d, best = i;
    }
    return best;
  }

  /// Moves tree `tree` one step towards target; the new node or -1.
  int extend(int tree, const VecX& target) {
    const int near = nearestIn(tree, target);
    const VecX& qn = roadmap_.node(near).q;
    const double d = space_.distance(qn, target);
    if (d < 1e-9) return -1;
    // The start tree walks forward from its nodes; the goal tree's edges lead into its nodes, so it grows along
    // the local path from the target into qn (what matters for forward-only walkers).
    const double f = options_.rrtStep / d;
    const VecX q = d <= options_.rrtStep ? target
                   : tree == 0 ? space_.steer(qn, target)->eval(f)
                               : space_.steer(target, qn)->eval(1 - f);
    if (!space_.isValid(q)) return -1;
    const LocalPathPtr p = grow(tree, qn, q);
    if (!p) return -1;
    // The edge keeps the path from the parent (the goal tree's is steered that way, as its cost always was).
    return add(q, tree, near, tree == 0 ? p : p->reversed());
  }

  /// Extends tree `tree` towards q until it reaches it (joining the trees) or is blocked.
  bool connect(int tree, const VecX& q, int other) {
    for (;;) {
      const int near = nearestIn(tree, q);
      const VecX& qn = roadmap_.node(near).q;
      const double d = space_.distance(qn, q);
      if (d <= options_.rrtStep) {
        const LocalPathPtr p = grow(tree, qn, q);
        if (!p) return false;
        roadmap_.addEdge(near, other, tree == 0 ? p : p->reversed());
        return true;
      }
      const int n = extend(tree, q);
      if (n < 0) return false;
    }
  }

  std::vector<int> tree_;
};

}  // namespace

std::unique_ptr<Planner> makeRrtConnect(Space& s, std::uint64_t seed, const PlannerOptions& o) {
  return std::make_unique<RrtConnect>(s, seed, o);
}

}  // namespace porter::planner
