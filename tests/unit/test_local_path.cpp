// Local paths as objects: the straight path of the test spaces, the reduced system's composite path (against the
// CompositePath steered directly, which is what every length and point was computed from before), and the
// roadmap edges and query segments that keep them.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.hpp"
#include "core/paths.hpp"
#include "core/scene_json.hpp"
#include "planner/composite_local_path.hpp"
#include "planner/linear_local_path.hpp"
#include "planner/path.hpp"
#include "planner/planner.hpp"
#include "planner/reduced_space.hpp"

using namespace porter;
using namespace porter::planner;

namespace {

bool sameBits(const VecX& a, const VecX& b) { return a.size() == b.size() && a == b; }

/// The unit square with one wall (x in [0.45, 0.55]) open at y > 0.8; straight local paths checked finely.
class OneWall : public Space {
public:
  int dimension() const override { return 2; }
  VecX sample(Rng& rng) override { return Vec2(rng.uniform(0, 1), rng.uniform(0, 1)); }
  bool isValid(const VecX& q) override {
    if (q[0] < 0 || q[0] > 1 || q[1] < 0 || q[1] > 1) return false;
    return !(q[0] >= 0.45 && q[0] <= 0.55 && q[1] < 0.8);
  }
  double distance(const VecX& a, const VecX& b) const override { return (a - b).norm(); }
  LocalPathPtr steer(const VecX& a, const VecX& b) const override {
    ++steered;
    return std::make_shared<LinearLocalPath>(a, b);
  }
  using Space::checkMotion;
  bool checkMotion(const LocalPath& path) override {
    const int n = std::max(2, static_cast<int>(std::ceil(path.length() / 0.005)));
    for (int i = 1; i < n; ++i)
      if (!isValid(path.eval(double(i) / n))) return false;
    path.setValidated(true);
    return true;
  }
  std::uint64_t collisionChecks() const override { return 0; }
  mutable int steered = 0;
};

/// Valid configurations of a shipped scene's reduced space, in pairs a short step apart.
std::vector<std::pair<VecX, VecX>> validPairs(ReducedSpace& space, int count, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<std::pair<VecX, VecX>> pairs;
  for (int tries = 0; tries < 20000 && static_cast<int>(pairs.size()) < count; ++tries) {
    const VecX a = space.sample(rng);
    if (!space.isValid(a)) continue;
    VecX b = space.sample(rng);
    b = a + 0.3 * (b - a);
    b[space.system().yawIndex()] = wrapAngle(b[space.system().yawIndex()]);
    if (space.isValid(b)) pairs.push_back({a, b});
  }
  return pairs;
}

}  // namespace

TEST(LinearLocalPath, EndsLengthAndReversal) {
  const Vec3 a(0.1, -2, 3), b(1.5, 0.25, -1);
  const LinearLocalPath p(a, b);
  EXPECT_TRUE(sameBits(p.eval(0), a));
  EXPECT_TRUE(sameBits(p.eval(1), b));
  EXPECT_TRUE(sameBits(p.eval(-1), a)) << "clamped";
  EXPECT_TRUE(sameBits(p.eval(2), b)) << "clamped";
  EXPECT_EQ(p.length(), (b - a).norm());
  EXPECT_TRUE(p.eval(0.25).isApprox(VecX(a + 0.25 * (b - a)), 1e-15));
  const LocalPathPtr r = p.reversed();
  EXPECT_TRUE(sameBits(r->start(), b));
  EXPECT_TRUE(sameBits(r->end(), a));
  EXPECT_EQ(r->length(), p.length());
  for (double t : {0.1, 0.5, 0.9}) EXPECT_TRUE(r->eval(t).isApprox(p.eval(1 - t), 1e-14)) << t;
  EXPECT_FALSE(p.validated());
}

class CompositeLocalPathOn : public ::testing::TestWithParam<const char*> {};

TEST_P(CompositeLocalPathOn, MatchesTheCompositePathSteeredDirectly) {
  const Scene s = loadScene(dataDir() + "/scenes/" + GetParam() + ".json");
  ReducedSpace space(s);
  const ReducedSystem& sys = space.system();
  const auto pairs = validPairs(space, 40, 3);
  ASSERT_GE(pairs.size(), 20u);
  for (const auto& [a, b] : pairs) {
    const LocalPathPtr p = space.steer(a, b);
    const auto* composite = dynamic_cast<const CompositeLocalPath*>(p.get());
    ASSERT_NE(composite, nullptr);
    EXPECT_FALSE(composite->built()) << "steered before anyone asked for a length or a point";
    const CompositePath direct = sys.steer(a, b);
    // The same numbers as the path steered from (a, b): its length is the edge cost the planners used.
    EXPECT_EQ(p->length(), direct.length());
    EXPECT_TRUE(composite->built());
    EXPECT_TRUE(sameBits(p->eval(0), a));
    EXPECT_TRUE(sameBits(p->eval(1), b));
    EXPECT_TRUE(sameBits(p->start(), a));
    EXPECT_TRUE(sameBits(p->end(), b));
    for (double t : {0.2, 0.5, 0.7}) EXPECT_TRUE(sameBits(p->eval(t), direct.eval(t)));
    EXPECT_EQ(space.steer(a, b).get(), p.get()) << "asked again, the same object (the space's cache)";
    const LocalPathPtr r = p->reversed();
    EXPECT_TRUE(sameBits(r->start(), b));
    EXPECT_TRUE(sameBits(r->end(), a));
    EXPECT_EQ(r->length(), sys.steer(b, a).length());
    if (space.symmetric()) {
      // The same curve the other way (numerically close: steered from the other end).
      EXPECT_NEAR(r->length(), p->length(), 1e-9 * (1 + p->length()));
      for (double t : {0.25, 0.5, 0.75}) EXPECT_LT(space.distance(r->eval(t), p->eval(1 - t)), 1e-6) << t;
    }
    // Validated by the motion validator when found valid at the scene's resolution, never at a coarser step.
    const LocalPathPtr fresh = std::make_shared<CompositeLocalPath>(sys, a, b);
    const bool coarse = space.checkMotionAt(*fresh, 0.2);
    EXPECT_FALSE(fresh->validated()) << coarse;
    const bool ok = space.checkMotion(*fresh);
    EXPECT_EQ(fresh->validated(), ok);
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, CompositeLocalPathOn, ::testing::Values("office", "factory"));

TEST(RoadmapLocalPaths, EdgesKeepTheCheckedPathsAndQueriesHandThemOn) {
  for (const std::string name : {"visprm", "prm", "rrtconnect"}) {
    OneWall w;
    auto p = makePlanner(name, w, 4);
    p->learn();
    const QueryResult r = p->query(Vec2(0.1, 0.2), Vec2(0.9, 0.2));
    ASSERT_TRUE(r.success) << name;
    const Roadmap& rm = p->roadmap();
    for (const RoadmapEdge& e : rm.edges()) {
      ASSERT_TRUE(e.path) << name;
      EXPECT_TRUE(sameBits(e.path->start(), rm.node(e.a).q)) << name;
      EXPECT_TRUE(sameBits(e.path->end(), rm.node(e.b).q)) << name;
      EXPECT_EQ(e.cost, e.path->length()) << name;
    }
    ASSERT_EQ(r.segments.size() + 1, r.waypoints.size()) << name;
    for (std::size_t i = 0; i < r.segments.size(); ++i) {
      EXPECT_TRUE(sameBits(r.segments[i]->start(), r.waypoints[i])) << name;
      EXPECT_TRUE(sameBits(r.segments[i]->end(), r.waypoints[i + 1])) << name;
    }
    // Smoothing and sampling work on them without steering the query's segments again.
    const Path raw = Path::along(r.waypoints, r.segments);
    const int before = w.steered;
    const Trajectory t = sampleTrajectory(raw, 0.5, 1.0, 25);
    EXPECT_EQ(w.steered, before) << name;
    EXPECT_NEAR(t.length, raw.length(), 1e-12);
    EXPECT_TRUE(sameBits(t.frames.back(), r.waypoints.back()));
  }
}

TEST(RoadmapLocalPaths, AnUndirectedEdgeWalkedBackwardsGivesTheReversedPath) {
  Roadmap rm;
  const int a = rm.addNode(Vec2(0, 0), NodeKind::Guard), b = rm.addNode(Vec2(1, 2), NodeKind::Guard);
  const int c = rm.addNode(Vec2(3, 2), NodeKind::Guard);
  rm.addEdge(a, b, std::make_shared<LinearLocalPath>(Vec2(0, 0), Vec2(1, 2)));
  rm.addEdge(c, b, std::make_shared<LinearLocalPath>(Vec2(3, 2), Vec2(1, 2)), true);
  const auto back = rm.localPaths({b, a});
  ASSERT_EQ(back.size(), 1u);
  EXPECT_TRUE(sameBits(back[0]->start(), Vec2(1, 2)));
  EXPECT_TRUE(sameBits(back[0]->end(), Vec2(0, 0)));
  EXPECT_EQ(rm.localPaths({c, b})[0].get(), rm.edges()[1].path.get()) << "walked its way: the edge's own";
  EXPECT_THROW(rm.localPaths({b, c}), Error) << "a directed edge can't be walked back";
  EXPECT_THROW(rm.localPaths({a, c}), Error) << "not joined";
  EXPECT_THROW(rm.addEdge(a, b, LocalPathPtr()), Error);
  EXPECT_THROW(Path::along({Vec2(0, 0), Vec2(1, 2)}, {std::make_shared<LinearLocalPath>(Vec2(0, 0), Vec2(1, 3))}),
               Error);
}

TEST(RoadmapLocalPaths, ALoadedRoadmapGetsItsPathsSteered) {
  OneWall w;
  auto p = makePlanner("visprm", w, 2);
  p->learn();
  const std::string file = (std::filesystem::temp_directory_path() / "porter_local_path_roadmap.json").string();
  const RoadmapFingerprint wall{"one_wall", "00000000000000ab", "visprm", 2, false};
  p->roadmap().save(file, wall);
  const Roadmap loaded = Roadmap::load(file, wall);
  for (const RoadmapEdge& e : loaded.edges()) EXPECT_FALSE(e.path);
  OneWall w2;
  auto q = makePlanner("visprm", w2, 2);
  q->setRoadmap(loaded);
  ASSERT_EQ(q->roadmap().edges().size(), p->roadmap().edges().size());
  for (std::size_t e = 0; e < loaded.edges().size(); ++e) {
    const RoadmapEdge& ed = q->roadmap().edges()[e];
    ASSERT_TRUE(ed.path);
    EXPECT_EQ(ed.cost, ed.path->length());
    EXPECT_TRUE(sameBits(ed.path->start(), q->roadmap().node(ed.a).q));
  }
  EXPECT_TRUE(q->query(Vec2(0.1, 0.2), Vec2(0.9, 0.2)).success);
  std::filesystem::remove(file);
}
