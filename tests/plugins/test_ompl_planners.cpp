// OMPL's planners through the plugin: they plan Porter's Space with its sampler, validity, steering and counts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/scene_json.hpp"
#include "planner/linear_local_path.hpp"
#include "planner/path_planning.hpp"
#include "planner/planner.hpp"
#include "planner/reduced_space.hpp"
#include "plugins/host/plugin_loader.hpp"

using namespace porter;
using namespace porter::planner;

#if PORTER_HAVE_OMPL

namespace {

/// Unit square, two walls with narrow gaps at opposite ends; the local path is a straight line checked finely.
class WallWorld : public Space {
public:
  int dimension() const override { return 2; }
  VecX sample(Rng& rng) override { return Vec2(rng.uniform(0, 1), rng.uniform(0, 1)); }
  bool isValid(const VecX& q) override {
    ++checks;
    if (q[0] < 0 || q[0] > 1 || q[1] < 0 || q[1] > 1) return false;
    if (q[0] >= 0.3 && q[0] <= 0.35 && !(q[1] >= 0.8 && q[1] <= 0.95)) return false;
    if (q[0] >= 0.65 && q[0] <= 0.7 && !(q[1] >= 0.05 && q[1] <= 0.2)) return false;
    return true;
  }
  double distance(const VecX& a, const VecX& b) const override { return (a - b).norm(); }
  LocalPathPtr steer(const VecX& a, const VecX& b) const override { return std::make_shared<LinearLocalPath>(a, b); }
  using Space::checkMotion;
  bool checkMotion(const LocalPath& path) override {
    ++motions;
    const int n = std::max(2, static_cast<int>(std::ceil(path.length() / 0.005)));
    for (int i = 1; i < n; ++i)
      if (!isValid(path.eval(double(i) / n))) return false;
    return true;
  }
  std::uint64_t collisionChecks() const override { return checks; }
  std::uint64_t checks = 0, motions = 0;
};

const Vec2 kStart(0.1, 0.5), kGoal(0.9, 0.5);

class OmplPlanners : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    const plugins::PluginRecord r = plugins::loadPlugin(std::string(PORTER_PLUGIN_DIR) + "/ompl_planners.so");
    ASSERT_TRUE(r.loaded) << r.error;
  }
};

const char* kNames[] = {"ompl:RRTConnect", "ompl:PRM", "ompl:LazyPRM", "ompl:LBKPIECE1",
                        "ompl:KPIECE1",    "ompl:BiEST", "ompl:SPARS"};

}  // namespace

TEST_F(OmplPlanners, EveryOneSolvesTheWallWorldThroughTheSpace) {
  for (const std::string name : kNames) {
    int ok = 0;
    for (int seed = 1; seed <= 5; ++seed) {
      WallWorld w;
      PlannerOptions o;
      o.rrtStep = 0.1;
      auto p = makePlanner(name, w, seed, o);
      EXPECT_EQ(p->name(), name);
      p->learn();
      const QueryResult r = p->query(kStart, kGoal);
      const std::uint64_t checksAfter = w.checks;
      if (!r.success) continue;
      ++ok;
      // The path is made of the space's local paths, each valid, from exactly the start to exactly the goal.
      EXPECT_TRUE(r.waypoints.front().isApprox(VecX(kStart))) << name;
      EXPECT_TRUE(r.waypoints.back().isApprox(VecX(kGoal))) << name;
      for (std::size_t i = 0; i + 1 < r.waypoints.size(); ++i)
        EXPECT_TRUE(w.checkMotion(r.waypoints[i], r.waypoints[i + 1])) << name << " segment " << i;
      // It went round the walls (a straight line would cross them).
      EXPECT_GT(r.waypoints.size(), 2u) << name;
      EXPECT_EQ(r.nodes.size(), r.waypoints.size());
      // The planner's checks are the space's, counted where Porter counts them.
      EXPECT_GT(w.motions, 0u) << name;
      EXPECT_EQ(p->stats().collisionChecks, checksAfter) << name;
      EXPECT_GT(p->stats().collisionChecks, 0u) << name;
    }
    EXPECT_GE(ok, 4) << name << " solved " << ok << " of 5";
  }
}

TEST_F(OmplPlanners, StopFunctionEndsTheQuery) {
  WallWorld w;
  auto p = makePlanner("ompl:RRTConnect", w, 1);
  const QueryResult r = p->query(kStart, kGoal, [] { return true; });
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.reason.find("stopped"), std::string::npos) << r.reason;
}

TEST_F(OmplPlanners, InvalidStartOrGoalIsReported) {
  WallWorld w;
  auto p = makePlanner("ompl:PRM", w, 1);
  const QueryResult r = p->query(Vec2(0.32, 0.5), kGoal);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.reason.find("start"), std::string::npos) << r.reason;
}

TEST_F(OmplPlanners, SameSeedSamePath) {
  std::vector<VecX> first;
  for (int run = 0; run < 2; ++run) {
    WallWorld w;
    auto p = makePlanner("ompl:RRTConnect", w, 7);
    const QueryResult r = p->query(kStart, kGoal);
    ASSERT_TRUE(r.success) << r.reason;
    if (run == 0) first = r.waypoints;
    else {
      ASSERT_EQ(first.size(), r.waypoints.size());
      for (std::size_t i = 0; i < first.size(); ++i) EXPECT_TRUE(first[i].isApprox(r.waypoints[i]));
    }
  }
}

TEST_F(OmplPlanners, EveryOneGivesTheSamePathForTheSameSeed) {
  // Seed 7, then 8, then 7 again in the same process: OMPL's process-wide seed generator and PRM's and SPARS's
  // timed, threaded roadmap growth must leave no trace between queries.
  auto run = [](const std::string& name, std::uint64_t seed, std::uint64_t* checks) {
    WallWorld w;
    PlannerOptions o;
    o.rrtStep = 0.1;
    auto p = makePlanner(name, w, seed, o);
    const QueryResult r = p->query(kStart, kGoal);
    *checks = w.checks;
    return r;
  };
  for (const std::string name : kNames) {
    std::uint64_t c1 = 0, c2 = 0, c3 = 0;
    const QueryResult a = run(name, 7, &c1);
    const QueryResult other = run(name, 8, &c2);
    const QueryResult b = run(name, 7, &c3);
    ASSERT_TRUE(a.success) << name << ": " << a.reason;
    ASSERT_TRUE(b.success) << name << ": " << b.reason;
    EXPECT_EQ(c1, c3) << name << ": not the same collision checks";
    ASSERT_EQ(a.waypoints.size(), b.waypoints.size()) << name;
    for (std::size_t i = 0; i < a.waypoints.size(); ++i)
      EXPECT_EQ(a.waypoints[i], b.waypoints[i]) << name << " waypoint " << i;
    // Another seed is another run (else the seed would not reach the planner).
    EXPECT_TRUE(!other.success || other.waypoints != a.waypoints || c2 != c1) << name;
  }
}

TEST_F(OmplPlanners, TheGuideThatSeedsPortersPlannersIsTheirFirstSamples) {
  // A guide through both gaps, seeded as PathPlanning seeds every planner: PRM's first milestones are exactly its
  // configurations, so its path goes through them (a drawn sample would never land on them exactly).
  const std::vector<VecX> guide = {Vec2(0.2, 0.7), Vec2(0.325, 0.875), Vec2(0.5, 0.5), Vec2(0.675, 0.125),
                                   Vec2(0.8, 0.3)};
  WallWorld w;
  PlannerOptions o;
  o.rrtStep = 0.1;
  auto p = makePlanner("ompl:PRM", w, 5, o);
  p->seed(guide);
  const QueryResult r = p->query(kStart, kGoal);
  ASSERT_TRUE(r.success) << r.reason;
  for (const VecX& g : {guide[1], guide[3]})
    EXPECT_NE(std::find(r.waypoints.begin(), r.waypoints.end(), g), r.waypoints.end()) << g.transpose();
  // A second query (failure recovery asks again) still starts from the guide.
  const QueryResult again = p->query(kStart, kGoal);
  ASSERT_TRUE(again.success) << again.reason;
  EXPECT_NE(std::find(again.waypoints.begin(), again.waypoints.end(), guide[1]), again.waypoints.end());
}

TEST_F(OmplPlanners, PlansAShippedSceneThroughTheReducedSpace) {
  Scene scene = loadScene(std::string(PORTER_DATA_DIR) + "/scenes/office.json");
  PathPlanningOptions o;
  o.planner = "ompl:RRTConnect";
  o.seed = 3;
  PathPlanning plan(scene, o);
  plan.learn();
  ASSERT_TRUE(plan.computePath()) << plan.reason();
  EXPECT_GT(plan.collisionChecks(), 0u);
}

#endif
