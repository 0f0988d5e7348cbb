// The whole pipeline (Algorithm 3) through `porter plan` with all stages: tuned animations free of residual
// collisions, closed grasps, frame counts that follow the duration, replanning after tuning failures, and a clear
// failure for an unreachable goal.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace {

std::string scenePath(const std::string& name) { return std::string(PORTER_DATA_DIR) + "/scenes/" + name + ".json"; }

nlohmann::json planAll(const std::string& scene, int seed, const std::string& out, CliResult* result = nullptr) {
  const CliResult r = runPorter("plan " + scene + " --seed " + std::to_string(seed) + " --out " + out);
  if (result) *result = r;
  EXPECT_EQ(r.status, 0) << r.err;
  return nlohmann::json::parse(readFile(out + "/report.json"));
}

void expectTunedAndClosed(const nlohmann::json& rep) {
  ASSERT_TRUE(rep["success"].get<bool>()) << rep.value("reason", "");
  EXPECT_EQ(rep["residual_collisions"]["after"].get<int>(), 0);
  EXPECT_LE(rep["closure_error_max_m"].get<double>(), 1e-3);
  for (const char* k : {"learn", "path", "trajectory", "locomotion", "manipulation", "residual_collisions", "total"})
    EXPECT_TRUE(rep["stages"][k].contains("seconds")) << k;
  for (const char* k : {"before", "after", "tuned_frames", "blocks"})
    EXPECT_TRUE(rep["residual_collisions"].contains(k)) << k;
  EXPECT_TRUE(rep.contains("retries"));
  const double fps = rep["fps"], dur = rep["duration_s"];
  EXPECT_NEAR(static_cast<double>(rep["frames"].get<int>()), dur * fps + 1, 1.01);
}

}  // namespace

TEST(Pipeline, WorkoutAllStages) {
  const std::string out = freshDir("pipe_workout");
  const auto rep = planAll(scenePath("workout"), 2, out);
  expectTunedAndClosed(rep);
  EXPECT_EQ(rep["stage"], "tune");
}

TEST(Pipeline, LivingRoomAllStages) {
  const std::string out = freshDir("pipe_living");
  expectTunedAndClosed(planAll(scenePath("living_room"), 1, out));
}

TEST(Pipeline, ColumnsAllStages) {
  const std::string out = freshDir("pipe_columns");
  expectTunedAndClosed(planAll(scenePath("columns"), 1, out));
}

TEST(Pipeline, OfficeAllStages) {
  const std::string out = freshDir("pipe_office");
  expectTunedAndClosed(planAll(scenePath("office"), 1, out));
}

TEST(Pipeline, SameSeedSameAnimation) {
  const std::string a = freshDir("pipe_seed_a"), b = freshDir("pipe_seed_b");
  planAll(scenePath("workout"), 4, a);
  planAll(scenePath("workout"), 4, b);
  EXPECT_EQ(readFile(a + "/animation.glb"), readFile(b + "/animation.glb"));
  EXPECT_EQ(readFile(a + "/path.json"), readFile(b + "/path.json"));
}

TEST(Pipeline, UnreachableGoalFailsClearly) {
  // The workout scene with its goal walled in: the planner must give up with a reason, not hang.
  auto scene = nlohmann::json::parse(readFile(scenePath("workout")));
  const auto goal = scene["goal"]["object"]["xyz"];
  const double gx = goal[0], gy = goal[1];
  for (int side = 0; side < 4; ++side) {
    const double dx = side == 0 ? 2.2 : side == 1 ? -2.2 : 0, dy = side == 2 ? 2.2 : side == 3 ? -2.2 : 0;
    const double hx = dx == 0 ? 2.3 : 0.05, hy = dy == 0 ? 2.3 : 0.05;
    scene["environment"].push_back(
        {{"name", "cage/wall_" + std::to_string(side)},
         {"shapes", {{{"type", "box"}, {"half_extents", {hx, hy, 1.5}}, {"xyz", {gx + dx, gy + dy, 1.5}}}}}});
  }
  const std::string dir = freshDir("pipe_unreachable");
  std::ofstream(dir + "/caged.json") << scene.dump(1);
  const auto t0 = std::chrono::steady_clock::now();
  const CliResult r = runPorter("plan " + dir + "/caged.json --seed 1 --out " + dir + "/out");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("failed"), std::string::npos) << r.err;
  const auto rep = nlohmann::json::parse(readFile(dir + "/out/report.json"));
  EXPECT_FALSE(rep["success"].get<bool>());
  EXPECT_FALSE(rep["reason"].get<std::string>().empty());
  EXPECT_LT(seconds, 300) << "an unreachable goal must end, not hang";
}
