// Stage I on the shipped scenes, through the library: success over seeds, and every frame of every trajectory
// valid (collision-free reduced model, cooperative constraints held).
#include <gtest/gtest.h>

#include <tuple>

#include "core/scene_json.hpp"
#include "planner/path_planning.hpp"

using namespace porter;
using namespace porter::planner;

namespace {

void planSeeds(const std::string& name, int seeds, int mustSucceed, const std::string& planner = "") {
  const Scene scene = loadScene(std::string(PORTER_DATA_DIR) + "/scenes/" + name + ".json");
  int ok = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    PathPlanningOptions o;
    o.seed = static_cast<std::uint64_t>(seed);
    o.planner = planner;
    PathPlanning plan(scene, o);
    plan.learn();
    if (!plan.computePath()) continue;
    ++ok;
    const Trajectory& t = plan.sample();
    ASSERT_GE(t.frames.size(), 2u);
    EXPECT_NEAR(static_cast<double>(t.frames.size()), std::floor(t.duration * t.fps) + 1, 1.01);
    int bad = 0;
    for (const VecX& q : t.frames) bad += !plan.space().isValid(q);
    EXPECT_EQ(bad, 0) << name << " seed " << seed << ": invalid frames";
    if (scene.object.keepHorizontal) {  // horizontal objects have no roll or pitch coordinates at all
      EXPECT_EQ(t.frames.front().size(), 4 + 3 * static_cast<long>(scene.characters.size()));
    }
  }
  EXPECT_GE(ok, mustSucceed) << name << " " << planner;
}

}  // namespace

// The criterion: at least 19 of 20 seeds (fewer seeds, all of them, where a run costs more).
TEST(StagePlan, Office) { planSeeds("office", 10, 10); }
TEST(StagePlan, Workout) { planSeeds("workout", 20, 19); }
TEST(StagePlan, Columns) { planSeeds("columns", 20, 19); }
TEST(StagePlan, LivingRoom) { planSeeds("living_room", 20, 19); }
// A walker and a robot at the two ends of a slab, who can't turn as one rigid body (§6.2). Fewer seeds than the
// others for the test's time; 20 seeds were measured by hand (see the planner's report).
TEST(StagePlan, Factory) { planSeeds("factory", 3, 3); }

// RRT-Connect and the basic PRM solve every scene too (one seed each, for time).
class EveryPlanner : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};
TEST_P(EveryPlanner, SolvesTheScene) { planSeeds(std::get<1>(GetParam()), 1, 1, std::get<0>(GetParam())); }
INSTANTIATE_TEST_SUITE_P(StagePlan, EveryPlanner,
                         ::testing::Combine(::testing::Values("prm", "rrtconnect"),
                                            ::testing::Values("office", "workout", "columns", "living_room",
                                                              "factory")),
                         [](const auto& info) {
                           return std::get<0>(info.param) + "_" + std::get<1>(info.param);
                         });
