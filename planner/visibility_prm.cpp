// Visibility PRM (Siméon, Laumond and Nissoux 2000; paper §3.1.1): a compact roadmap of guards, which see no
// other guard, and connectors, which see guards of two or more components and join them.
#include <algorithm>

#include "planner/planner.hpp"

namespace porter::planner {

namespace {

class VisibilityPrm final : public Planner {
public:
  using Planner::Planner;
  std::string name() const override { return "visprm"; }

  bool step() override {
    VecX q;
    const Draw draw = drawSample(q);
    if (draw != Draw::Sample) return draw == Draw::Failed;
    // For each component, the first guard (nearest first) that sees q.
    std::vector<int> seenGuard;      // one guard per component that sees q
    std::vector<Link> seenLink;
    std::vector<int> seenComponent;
    for (int i : nearest(q, -1)) {
      const RoadmapNode& n = roadmap_.node(i);
      if (n.kind != NodeKind::Guard && n.kind != NodeKind::Guide) continue;  // guide nodes guard their stretch
      const int c = roadmap_.component(i);
      if (std::find(seenComponent.begin(), seenComponent.end(), c) != seenComponent.end()) continue;
      if (space_.distance(q, n.q) > options_.maxConnectDistance) break;  // sorted: the rest are farther
      const Link l = probe(q, n.q);
      if (l.any()) {
        seenGuard.push_back(i);
        seenLink.push_back(l);
        seenComponent.push_back(c);
      }
    }
    if (seenGuard.empty()) {
      roadmap_.addNode(q, NodeKind::Guard);  // sees nothing: a new guard
      stats_.consecutiveFailures = 0;
    } else if (seenGuard.size() >= 2) {
      const int c = roadmap_.addNode(q, NodeKind::Connector);  // joins components
      for (std::size_t k = 0; k < seenGuard.size(); ++k) addLink(c, seenGuard[k], seenLink[k]);
      stats_.consecutiveFailures = 0;
    } else {
      ++stats_.consecutiveFailures;  // seen by one component only: adds nothing
    }
    return stats_.consecutiveFailures < options_.maxFailures;
  }
};

}  // namespace

std::unique_ptr<Planner> makeVisibilityPrm(Space& s, std::uint64_t seed, const PlannerOptions& o) {
  return std::make_unique<VisibilityPrm>(s, seed, o);
}

}  // namespace porter::planner
