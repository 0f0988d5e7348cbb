// porter verify on what porter plan exports: it reads the real animation.glb, checks every frame, agrees with the
// plan's own closure figure, and its exit status says whether the file is clean. Broken input is refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

TEST(CliVerify, ChecksEveryFrameOfTheWorkoutAnimation) {
  const std::string out = freshDir("verify_workout");
  const std::string scene = std::string(PORTER_DATA_DIR) + "/scenes/workout.json";
  const CliResult plan = runPorter("plan " + scene + " --stage animate --seed 2 --out " + out);
  ASSERT_EQ(plan.status, 0) << plan.err;
  const auto rep = nlohmann::json::parse(readFile(out + "/report.json"));

  const CliResult r = runPorter("verify " + out + "/animation.glb --json " + out + "/verify.json");
  ASSERT_TRUE(r.status == 0 || r.status == 5) << r.status << ": " << r.err;
  const auto v = nlohmann::json::parse(readFile(out + "/verify.json"));
  EXPECT_EQ(r.status == 0, v["clean"].get<bool>()) << "exit 0 exactly when clean, 5 otherwise";
  EXPECT_EQ(v["frames"], rep["frames"]) << "every frame of the animation";
  EXPECT_EQ(v["nodes"]["characters"], 2);
  EXPECT_EQ(v["nodes"]["environment"], 40) << "every environment item of the workout scene";
  EXPECT_TRUE(v["nodes"]["object"].get<bool>());
  EXPECT_GT(v["pair_tests"].get<long>(), 0);
  EXPECT_EQ(v["grasps"]["source"], "extras") << "the exporter writes each grasp's holding body and frame";
  EXPECT_EQ(v["grasps"]["holding_bodies"],
            (nlohmann::json{"collision/athlete/l_hand", "collision/athlete/r_hand", "collision/robot/wrist_3_link"}))
      << "the two hands and the gripper's link, and no forearm";
  EXPECT_DOUBLE_EQ(v["grasp_tolerance_m"].get<double>(), 2e-3);
  // The deepest contact of every pair in contact; only the holding bodies may reach 2 mm into the object.
  for (const auto& c : v["contacts"]) {
    EXPECT_GE(c["max_depth_m"].get<double>(), 0);
    EXPECT_LE(c["frames_over"].get<int>(), c["frames"].get<int>());
    const bool held = c["a"] == "collision/object" &&
                      std::find(v["grasps"]["holding_bodies"].begin(), v["grasps"]["holding_bodies"].end(), c["b"]) !=
                          v["grasps"]["holding_bodies"].end();
    EXPECT_DOUBLE_EQ(c["allowed_m"].get<double>(), held ? 2e-3 : 1e-3) << c["a"] << " x " << c["b"];
  }
  EXPECT_TRUE(v["loose_hands"].empty()) << "every hand on the board holds it";
  // Closure measured from the file agrees with the plan's own figure.
  ASSERT_TRUE(v["closure"]["checked"].get<bool>());
  EXPECT_NEAR(v["closure"]["max_m"].get<double>(), rep["closure_error_max_m"].get<double>(), 1e-5);
  EXPECT_LE(v["closure"]["max_m"].get<double>(), 1e-3);
  const auto& i = v["intersections"];
  EXPECT_EQ(i["count"].get<int>(), i["environment"].get<int>() + i["between_characters"].get<int>() +
                                       i["with_object"].get<int>());
  EXPECT_EQ(v["clean"].get<bool>(), i["count"] == 0 && v["closure"]["frames_over_tolerance"] == 0);
  EXPECT_NE(r.out.find(v["clean"].get<bool>() ? "clean" : "NOT CLEAN"), std::string::npos) << r.out;
}

TEST(CliVerify, BrokenInputIsRefused) {
  const std::string dir = freshDir("verify_bad");
  const CliResult missing = runPorter("verify " + dir + "/nosuch.glb");
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.err.find("nosuch.glb"), std::string::npos) << missing.err;

  const std::string scene = std::string(PORTER_DATA_DIR) + "/scenes/workout.json";
  const CliResult notGlb = runPorter("verify " + scene);
  EXPECT_EQ(notGlb.status, 1);
  EXPECT_NE(notGlb.err.find("magic"), std::string::npos) << notGlb.err;

  ASSERT_EQ(runPorter("plan " + scene + " --stage animate --seed 2 --out " + dir).status, 0);
  const std::string glb = readFile(dir + "/animation.glb");
  std::ofstream(dir + "/cut.glb", std::ios::binary).write(glb.data(), std::streamsize(glb.size() / 2));
  const CliResult cut = runPorter("verify " + dir + "/cut.glb");
  EXPECT_EQ(cut.status, 1);
  EXPECT_NE(cut.err.find("truncated"), std::string::npos) << cut.err;

  // The plan's output directory stands for its animation.glb; a directory without one is refused by name.
  const CliResult byDir = runPorter("verify " + dir);
  EXPECT_TRUE(byDir.status == 0 || byDir.status == 5) << byDir.err;
  EXPECT_EQ(byDir.status, runPorter("verify " + dir + "/animation.glb").status);
  EXPECT_NE(byDir.out.find("frames"), std::string::npos) << byDir.out;
  const std::string empty = freshDir("verify_empty");
  const CliResult noGlb = runPorter("verify " + empty);
  EXPECT_EQ(noGlb.status, 1);
  EXPECT_NE(noGlb.err.find("without an animation.glb"), std::string::npos) << noGlb.err;

  EXPECT_NE(runPorter("verify " + dir + "/animation.glb --tolerance x").status, 0);
  EXPECT_NE(runPorter("verify " + dir + "/animation.glb --tolerance -1").status, 0);
  EXPECT_NE(runPorter("verify").status, 0);
}
