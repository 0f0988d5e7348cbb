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

/// The independent pass: `porter verify` re-checks the exported triangle meshes frame by frame (1 mm).
void expectVerified(const std::string& out) {
  const CliResult v = runPorter("verify " + out + "/animation.glb --tolerance 0.001");
  EXPECT_EQ(v.status, 0) << v.out << v.err;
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
  expectVerified(out);
}

TEST(Pipeline, LivingRoomAllStages) {
  const std::string out = freshDir("pipe_living");
  expectTunedAndClosed(planAll(scenePath("living_room"), 1, out));
  expectVerified(out);
}

TEST(Pipeline, ColumnsAllStages) {
  const std::string out = freshDir("pipe_columns");
  expectTunedAndClosed(planAll(scenePath("columns"), 1, out));
  expectVerified(out);
}

// The paper's second scene (§6.2): a mannequin and a robot carry a slab through an industrial hall.
TEST(Pipeline, FactoryAllStages) {
  const std::string out = freshDir("pipe_factory");
  expectTunedAndClosed(planAll(scenePath("factory"), 1, out));
  expectVerified(out);
}

// The paper's first scene (§6.1): through two doorways, the arms tuned where they meet a jamb.
TEST(Pipeline, OfficeAllStages) {
  const std::string out = freshDir("pipe_office");
  expectTunedAndClosed(planAll(scenePath("office"), 1, out));
  expectVerified(out);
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
  const CliResult r = runPorter("plan " + dir + "/caged.json --seed 1 --time-limit 4 --quiet --out " + dir + "/out");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("failed"), std::string::npos) << r.err;
  const auto rep = nlohmann::json::parse(readFile(dir + "/out/report.json"));
  EXPECT_FALSE(rep["success"].get<bool>());
  EXPECT_FALSE(rep["reason"].get<std::string>().empty());
  // Typed: COMPUTEPATH learned on until the time limit, start and goal still apart, the planner's words kept.
  EXPECT_EQ(rep["failure"]["stage"], "plan") << rep["failure"];
  EXPECT_EQ(rep["failure"]["kind"], "timed_out") << rep["failure"];
  EXPECT_EQ(rep["failure"]["path"]["kind"], "timed_out") << rep["failure"];
  EXPECT_NE(rep["reason"].get<std::string>().find("components"), std::string::npos) << rep["reason"];
  EXPECT_EQ(rep["failure"]["message"], rep["reason"]);
  ASSERT_EQ(rep["attempts"].size(), 1u);
  EXPECT_EQ(rep["attempts"][0]["outcome"], "no_path") << rep["attempts"];
  EXPECT_LT(seconds, 60) << "an unreachable goal must end at the time limit, not hang";
}

namespace {

/// The office's delivery boy and pizza boxes in a room split by a partition with two doors: the straight way
/// through door A under a lintel at 1.38 m (the boxes, 1.13–1.31 m, pass; a 1.75 m walker does not, however
/// he bends), and a detour through the full-height door B.
std::string writeLowDoorScene(const std::string& dir) {
  auto scene = nlohmann::json::parse(readFile(scenePath("office")));
  scene["name"] = "low_door";
  auto box = [](const std::string& name, double hx, double hy, double hz, double x, double y, double z) {
    return nlohmann::json{{"name", name},
                          {"shapes", {{{"type", "box"}, {"half_extents", {hx, hy, hz}}, {"xyz", {x, y, z}}}}}};
  };
  nlohmann::json env = nlohmann::json::array();
  env.push_back(box("floor", 5, 3.5, 0.05, 4, 0, -0.06));
  env.push_back(box("wall_south", 5, 0.05, 1.2, 4, -3.05, 1.2));
  env.push_back(box("wall_north", 5, 0.05, 1.2, 4, 3.05, 1.2));
  env.push_back(box("wall_west", 0.05, 3, 1.2, -0.55, 0, 1.2));
  env.push_back(box("wall_east", 0.05, 3, 1.2, 8.55, 0, 1.2));
  env.push_back(box("partition_1", 0.1, 1.15, 1.2, 4, -1.85, 1.2));   // y -3 .. -0.7
  env.push_back(box("partition_2", 0.1, 0.45, 1.2, 4, 1.15, 1.2));    // y 0.7 .. 1.6: door A below, door B above
  env.push_back(box("partition_3", 0.1, 0.2, 1.2, 4, 2.8, 1.2));      // y 2.6 .. 3
  env.push_back(box("lintel_a", 0.3, 0.7, 0.51, 4, 0, 1.89));         // z 1.38 .. 2.4 over door A
  scene["environment"] = env;
  scene["start"] = {{"characters", {{"delivery_boy", {0.6, 0.0, 0.0}}}},
                    {"object", {{"yaw", 0.0}, {"xyz", {1.02, 0.0, 1.22}}}}};
  scene["goal"] = {{"characters", {{"delivery_boy", {6.9, 0.0, 0.0}}}},
                   {"object", {{"yaw", 0.0}, {"xyz", {7.32, 0.0, 1.22}}}}};
  scene["parameters"]["ntry"] = 10;
  const std::string file = dir + "/low_door.json";
  std::ofstream(file) << scene.dump(1);
  return file;
}

}  // namespace

TEST(Pipeline, TuningFailureIsReportedWithItsFrame) {
  const std::string dir = freshDir("pipe_low_door_0");
  const std::string scene = writeLowDoorScene(dir);
  // With no retry allowed the first path, under the lintel, is all there is: tuning fails and says so.
  const CliResult none = runPorter("plan " + scene + " --seed 1 --ntry 0 --out " + dir + "/none");
  EXPECT_NE(none.status, 0);
  const auto failed = nlohmann::json::parse(readFile(dir + "/none/report.json"));
  EXPECT_FALSE(failed["success"].get<bool>());
  EXPECT_NE(failed["reason"].get<std::string>().find("tuning"), std::string::npos) << failed["reason"];
  EXPECT_GT(failed["residual_collisions"]["after"].get<int>(), 0);
  // The same, typed: run() gave up on a tuning failure, with the block it concerns.
  const nlohmann::json& f = failed["failure"];
  EXPECT_EQ(f["stage"], "run") << f;
  EXPECT_EQ(f["kind"], "replanning_exhausted") << f;
  EXPECT_EQ(f["retries"], 0) << f;
  EXPECT_EQ(f["message"], failed["reason"]) << f;
  EXPECT_TRUE(f["cause"] == "tuning_failed" || f["cause"] == "still_colliding") << f;
  if (f["cause"] == "tuning_failed") {
    EXPECT_EQ(f["character"], "delivery_boy") << f;
    EXPECT_TRUE(f.contains("chain")) << f;
    ASSERT_EQ(f["frames"].size(), 2u) << f;
    EXPECT_LE(f["frames"][0].get<int>(), f["frames"][1].get<int>());
  }
  ASSERT_EQ(failed["attempts"].size(), 1u);
  const nlohmann::json& attempt = failed["attempts"][0];
  EXPECT_EQ(attempt["outcome"], "tuning_failed") << attempt;
  const int frame = attempt["failure"]["frame"].get<int>();
  EXPECT_GE(frame, 0);
  EXPECT_EQ(attempt["failure"]["stage"], "tune") << attempt;
  EXPECT_EQ(attempt["failure"]["kind"], f["cause"]) << attempt;
  EXPECT_EQ(attempt["message"].get<std::string>().rfind("tuning failed at frame " + std::to_string(frame) + ": ", 0), 0u)
      << attempt;
}

TEST(Pipeline, TuningFailureRemovesTheEdgeAndReplans) {
  const std::string dir = freshDir("pipe_low_door");
  const std::string scene = writeLowDoorScene(dir);
  // With retries, GLOBAL PLANNING removes the edges under the lintel and finds door B.
  const auto rep = planAll(scene, 1, dir + "/retry");
  expectTunedAndClosed(rep);
  EXPECT_GE(rep["retries"].get<int>(), 1);
  const auto path = nlohmann::json::parse(readFile(dir + "/retry/path.json"));
  double maxY = -1e9;
  for (const auto& f : path["frames"]) maxY = std::max(maxY, f["q"][1].get<double>());
  EXPECT_GT(maxY, 1.5) << "the tuned animation should go through door B";
  expectVerified(dir + "/retry");
}
