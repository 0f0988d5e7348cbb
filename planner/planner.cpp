#include "planner/planner.hpp"

#include <algorithm>
#include <map>
#include <numeric>

#include "core/error.hpp"

namespace porter::planner {

Planner::Planner(Space& space, std::uint64_t seed, PlannerOptions options)
    : space_(space), rng_(seed), options_(options) {}

void Planner::learn(const StopFn& stop, const std::function<void(double)>& progressFn) {
  while (!(stop && stop())) {
    const bool more = step();
    stats_.collisionChecks = space_.collisionChecks();
    if (progressFn) progressFn(progress());
    if (!more) break;
  }
}

double Planner::progress() const {
  return std::min(1.0, static_cast<double>(stats_.consecutiveFailures) / std::max(1, options_.maxFailures));
}

void Planner::setRoadmap(Roadmap r) {
  roadmap_ = std::move(r);
  for (int e = 0; e < static_cast<int>(roadmap_.edges().size()); ++e) {
    const RoadmapEdge& ed = roadmap_.edges()[e];
    if (!ed.path) roadmap_.setPath(e, space_.steer(roadmap_.node(ed.a).q, roadmap_.node(ed.b).q));
  }
}

Planner::Link Planner::probe(const VecX& a, const VecX& b, bool capped) {
  Link l;
  if (capped && space_.distance(a, b) > options_.maxConnectDistance) return l;
  l.there = space_.steer(a, b);
  l.forward = space_.checkMotion(*l.there);
  if (space_.symmetric()) {
    l.backward = l.forward;
  } else {
    l.back = space_.steer(b, a);
    l.backward = space_.checkMotion(*l.back);
  }
  return l;
}

void Planner::addLink(int a, int b, const Link& l) {
  if (l.forward && l.backward && space_.symmetric()) {
    roadmap_.addEdge(a, b, l.there);
    return;
  }
  if (l.forward) roadmap_.addEdge(a, b, l.there, true);
  if (l.backward) roadmap_.addEdge(b, a, l.back, true);
}

void Planner::seed(const std::vector<VecX>& chain) {
  std::vector<int> added;
  for (const VecX& q : chain) {
    if (!space_.isValid(q)) continue;
    const int n = roadmap_.addNode(q, NodeKind::Guide);
    // Link to the last few seeds: a failed step can be bridged by the one before.
    for (int k = static_cast<int>(added.size()) - 1, tries = 0; k >= 0 && tries < 3; --k, ++tries) {
      // Not capped by maxConnectDistance: a step of the guide was checked already, and a wide group's turning
      // step can measure more than the cap (a broken chain leaves the roadmap without its way through).
      const Link l = probe(roadmap_.node(added[k]).q, q, false);
      if (l.any()) {
        addLink(added[k], n, l);
        break;
      }
    }
    added.push_back(n);
  }
}

std::vector<int> Planner::nearest(const VecX& q, int k) const {
  std::vector<std::pair<double, int>> d;
  d.reserve(roadmap_.numNodes());
  for (int i = 0; i < roadmap_.numNodes(); ++i) {
    if (roadmap_.node(i).kind == NodeKind::Query) continue;
    d.push_back({space_.distance(q, roadmap_.node(i).q), i});
  }
  const std::size_t n = k < 0 ? d.size() : std::min<std::size_t>(d.size(), k);
  std::partial_sort(d.begin(), d.begin() + n, d.end());
  std::vector<int> r(n);
  for (std::size_t i = 0; i < n; ++i) r[i] = d[i].second;
  return r;
}

bool Planner::sampleValid(VecX& q, int attempts) {
  for (int i = 0; i < attempts; ++i) {
    q = space_.sample(rng_);
    if (space_.isValid(q)) return true;
  }
  return false;
}

Planner::Draw Planner::drawSample(VecX& q) {
  ++stats_.iterations;
  if (roadmap_.numNodes() >= nodeCap()) return Draw::Capped;
  if (!sampleValid(q)) {
    ++stats_.consecutiveFailures;
    return Draw::Failed;
  }
  return Draw::Sample;
}

QueryResult Planner::query(const VecX& start, const VecX& goal, const StopFn& stop) {
  QueryResult r;
  if (!space_.isValid(start)) {
    r.reason = "the start configuration is not valid (collision or constraint)";
    return r;
  }
  if (!space_.isValid(goal)) {
    r.reason = "the goal configuration is not valid (collision or constraint)";
    return r;
  }
  roadmap_.removeQueryNodes();
  const int s = roadmap_.addNode(start, NodeKind::Query);
  const int g = roadmap_.addNode(goal, NodeKind::Query);
  addLink(s, g, probe(start, goal));
  // Links each query node to its nearest nodes: a few tries per component, none once joined to it.
  auto link = [&](int qn, int from) {
    std::map<int, int> tries;
    int attempts = 0;
    for (int i : nearest(roadmap_.node(qn).q, -1)) {
      if (i < from) continue;
      if (attempts >= options_.queryNeighbours) break;
      const int c = roadmap_.component(i);
      if (tries[c] >= 3) continue;
      ++tries[c];
      ++attempts;
      addLink(qn, i, probe(roadmap_.node(qn).q, roadmap_.node(i).q));
    }
  };
  link(s, 0);
  link(g, 0);
  auto heuristic = [&](int n) { return space_.distance(roadmap_.node(n).q, goal); };
  struct Phase {
    bool& flag;
    explicit Phase(bool& f) : flag(f) { flag = true; }
    ~Phase() { flag = false; }
  } phase(querying_);
  for (long extra = 0;; ++extra) {
    if (roadmap_.component(s) == roadmap_.component(g)) {
      if (const auto path = roadmap_.shortestPath(s, g, heuristic)) {
        stats_.collisionChecks = space_.collisionChecks();
        r.success = true;
        r.nodes = *path;
        for (int n : *path) r.waypoints.push_back(roadmap_.node(n).q);
        r.segments = roadmap_.localPaths(*path);
        return r;
      }
    }
    if ((stop && stop()) || extra >= options_.maxQueryIterations) {
      r.reason = stop && stop() ? "stopped before start and goal were connected"
                                : "start and goal are not connected: the roadmap found no way between them";
      stats_.collisionChecks = space_.collisionChecks();
      return r;
    }
    // Learn more, then link the query nodes to what was added.
    const int before = roadmap_.numNodes();
    if (!step() && roadmap_.numNodes() >= nodeCap()) {
      r.reason = "start and goal are not connected after " + std::to_string(roadmap_.numNodes()) + " roadmap nodes";
      stats_.collisionChecks = space_.collisionChecks();
      return r;
    }
    for (int i = before; i < roadmap_.numNodes(); ++i)
      for (int qn : {s, g}) addLink(qn, i, probe(roadmap_.node(qn).q, roadmap_.node(i).q));
  }
}

// Defined in one file per planner.
std::unique_ptr<Planner> makeVisibilityPrm(Space&, std::uint64_t, const PlannerOptions&);
std::unique_ptr<Planner> makeBasicPrm(Space&, std::uint64_t, const PlannerOptions&);
std::unique_ptr<Planner> makeRrtConnect(Space&, std::uint64_t, const PlannerOptions&);

namespace {

// The built-ins are there from the first use on: a function-local static is initialised once.
std::map<std::string, PlannerFactory>& registry() {
  static std::map<std::string, PlannerFactory> r{
      {"visprm", makeVisibilityPrm}, {"prm", makeBasicPrm}, {"rrtconnect", makeRrtConnect}};
  return r;
}

}  // namespace

void registerPlanner(const std::string& name, PlannerFactory factory) {
  registry()[name] = std::move(factory);
}

std::vector<std::string> plannerNames() {
  std::vector<std::string> r;
  for (const auto& [n, f] : registry()) r.push_back(n);
  return r;
}

std::unique_ptr<Planner> makePlanner(const std::string& name, Space& space, std::uint64_t seed,
                                     const PlannerOptions& options) {
  auto it = registry().find(name);
  if (it == registry().end()) {
    std::string known;
    for (const auto& n : plannerNames()) known += (known.empty() ? "" : ", ") + n;
    throw Error("unknown planner '" + name + "' (known: " + known + ")");
  }
  return it->second(space, seed, options);
}

}  // namespace porter::planner
