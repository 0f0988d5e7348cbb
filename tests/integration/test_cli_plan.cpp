#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "cli_runner.hpp"

TEST(CliPlan, OfficeStagePlanWritesReportAndPath) {
  const std::string out = freshDir("plan_office");
  const std::string scene = std::string(PORTER_DATA_DIR) + "/scenes/office.json";
  const CliResult r = runPorter("plan " + scene + " --stage plan --seed 3 --out " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rep = nlohmann::json::parse(readFile(out + "/report.json"));
  EXPECT_TRUE(rep["success"].get<bool>());
  EXPECT_EQ(rep["seed"], 3);
  EXPECT_EQ(rep["planner"], "visprm");
  EXPECT_GT(rep["collision_checks"].get<long>(), 0);
  for (const char* k : {"nodes", "guards", "connectors", "edges"}) EXPECT_TRUE(rep["roadmap"].contains(k)) << k;
  for (const char* k : {"learn", "path", "trajectory"}) EXPECT_TRUE(rep["stages"][k].contains("seconds")) << k;
  // Where learning went: the lattice guide's share of it, and its expansions.
  const auto& learn = rep["stages"]["learn"];
  EXPECT_GT(learn["guide_expansions"].get<int>(), 0);
  EXPECT_GT(learn["guide_seconds"].get<double>(), 0);
  EXPECT_LE(learn["guide_seconds"].get<double>(), learn["seconds"].get<double>());
  EXPECT_TRUE(rep["profile"].contains("middle_rejections"));
  const auto path = nlohmann::json::parse(readFile(out + "/path.json"));
  EXPECT_EQ(path["frames"].size(), rep["frames"].get<std::size_t>());
  EXPECT_EQ(path["frames"][0]["q"].size(), 7u);
  // Frames follow the duration at the scene's rate.
  const double fps = rep["fps"], dur = rep["duration_s"];
  EXPECT_NEAR(static_cast<double>(rep["frames"].get<int>()), dur * fps + 1, 1.01);
}

TEST(CliPlan, SameSeedSamePath) {
  const std::string a = freshDir("plan_a"), b = freshDir("plan_b");
  const std::string scene = std::string(PORTER_DATA_DIR) + "/scenes/office.json";
  ASSERT_EQ(runPorter("plan " + scene + " --stage plan --seed 5 --out " + a).status, 0);
  ASSERT_EQ(runPorter("plan " + scene + " --stage plan --seed 5 --out " + b).status, 0);
  EXPECT_EQ(readFile(a + "/path.json"), readFile(b + "/path.json"));
}

TEST(CliPlan, RoadmapIsSavedReusedAndRefusedForAnotherScene) {
  const std::string dir = freshDir("plan_roadmap");
  const std::string office = std::string(PORTER_DATA_DIR) + "/scenes/office.json";
  const std::string columns = std::string(PORTER_DATA_DIR) + "/scenes/columns.json";
  ASSERT_EQ(runPorter("plan " + office + " --stage plan --roadmap " + dir + "/rm.json --out " + dir + "/1").status, 0);
  const CliResult again = runPorter("plan " + office + " --stage plan --roadmap " + dir + "/rm.json --out " + dir + "/2");
  ASSERT_EQ(again.status, 0) << again.err;
  const auto rep = nlohmann::json::parse(readFile(dir + "/2/report.json"));
  EXPECT_TRUE(rep["roadmap"]["loaded"].get<bool>());
  const CliResult other = runPorter("plan " + columns + " --stage plan --roadmap " + dir + "/rm.json --out " + dir + "/3");
  EXPECT_NE(other.status, 0);
  EXPECT_NE(other.err.find("roadmap"), std::string::npos) << other.err;
}

TEST(CliPlan, OutputsAreWholeFilesAndWhatIsNoRoadmapIsLeftAlone) {
  namespace fs = std::filesystem;
  const std::string dir = freshDir("plan_atomic");
  const std::string office = std::string(PORTER_DATA_DIR) + "/scenes/office.json";
  // Written twice over the same files: only the finished files remain, no temporary beside them.
  for (int run = 0; run < 2; ++run)
    ASSERT_EQ(runPorter("plan " + office + " --stage plan --seed 2 --roadmap " + dir + "/rm.json --out " + dir).status, 0);
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  EXPECT_EQ(names, (std::set<std::string>{"path.json", "report.json", "rm.json"}));
  const auto rm = nlohmann::json::parse(readFile(dir + "/rm.json"));
  EXPECT_EQ(rm["format"], "porter-roadmap");
  EXPECT_EQ(rm["fingerprint"]["scene"], "office");
  // A scene given as the roadmap is refused for what it is, and not overwritten by a learned roadmap.
  const std::string notRoadmap = dir + "/scene_copy.json";
  fs::copy_file(office, notRoadmap);
  const CliResult r = runPorter("plan " + office + " --stage plan --roadmap " + notRoadmap + " --out " + dir + "/x");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("not a Porter roadmap file"), std::string::npos) << r.err;
  EXPECT_EQ(readFile(notRoadmap), readFile(office));
}

TEST(CliPlan, BadOptionsAreRefused) {
  const std::string scene = std::string(PORTER_DATA_DIR) + "/scenes/office.json";
  EXPECT_NE(runPorter("plan " + scene + " --seed x").status, 0);
  EXPECT_NE(runPorter("plan " + scene + " --planner nosuch --out /tmp/porter_it_nosuch").status, 0);
  EXPECT_NE(runPorter("plan " + scene + " --bogus 1").status, 0);
}

TEST(CliPlan, AnimateStageClosesEveryGraspAndExports) {
  // The workout scene: a mannequin and a robot; stage I then GENERATEANIMATION (locomotion + arm IK), exports.
  const std::string out = freshDir("animate_workout");
  const std::string scene = std::string(PORTER_DATA_DIR) + "/scenes/workout.json";
  const CliResult r = runPorter("plan " + scene + " --stage animate --seed 2 --out " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rep = nlohmann::json::parse(readFile(out + "/report.json"));
  EXPECT_TRUE(rep["success"].get<bool>());
  EXPECT_LE(rep["closure_error_max_m"].get<double>(), 1e-3);
  EXPECT_EQ(rep["ik_failures"].get<int>(), 0);
  for (const char* k : {"locomotion", "manipulation"}) EXPECT_TRUE(rep["stages"][k].contains("seconds")) << k;
  EXPECT_TRUE(rep.contains("foot_sliding_m_per_step"));
  EXPECT_FALSE(readFile(out + "/animation.glb").empty());
  EXPECT_NE(readFile(out + "/athlete.bvh").find("HIERARCHY"), std::string::npos);
  // Khronos' validator, when set-up installed it.
  const std::string validator = std::string(PORTER_SOURCE_DIR) + "/scripts/gltf_validate.js";
  if (std::system("command -v node >/dev/null 2>&1") == 0) {
    const int v = std::system(("node " + validator + " " + out + "/animation.glb >/dev/null 2>&1").c_str());
    EXPECT_EQ(v, 0) << "gltf-validator reported errors";
  }
}
