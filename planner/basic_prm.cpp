// Basic PRM (Kavraki et al. 1996): every valid sample is kept and linked to its nearest neighbours.
#include "planner/planner.hpp"

namespace porter::planner {

namespace {

class BasicPrm final : public Planner {
public:
  using Planner::Planner;
  std::string name() const override { return "prm"; }

  bool step() override {
    VecX q;
    const Draw draw = drawSample(q);
    if (draw != Draw::Sample) return draw == Draw::Failed;
    const std::vector<int> near = nearest(q, options_.neighbours);
    const int n = roadmap_.addNode(q, NodeKind::Guard);
    bool joinedNew = near.empty();
    for (int i : near) {
      // Same-component links add cycles only; skip them to save checks.
      if (roadmap_.component(i) == roadmap_.component(n)) continue;
      addLink(n, i, probe(q, roadmap_.node(i).q));
    }
    // A node that merged nothing and saw nothing is a "failure" only for the stop criterion's sake when it
    // connected to an existing component (the region was already covered).
    for (int i : near)
      if (roadmap_.component(i) == roadmap_.component(n)) joinedNew = false;
    stats_.consecutiveFailures = joinedNew ? 0 : stats_.consecutiveFailures + 1;
    return stats_.consecutiveFailures < options_.maxFailures;
  }
};

}  // namespace

std::unique_ptr<Planner> makeBasicPrm(Space& s, std::uint64_t seed, const PlannerOptions& o) {
  return std::make_unique<BasicPrm>(s, seed, o);
}

}  // namespace porter::planner
