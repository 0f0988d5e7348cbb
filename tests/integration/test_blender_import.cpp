// The exports open in Blender (issue: "opens in Blender", "re-imports into Blender"): the glTF's nodes and its
// animation, the BVH as a 20-bone armature over every frame. Blender runs headless on the real files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

TEST(BlenderImport, GltfAndBvhOfTheWorkoutOpen) {
  ASSERT_EQ(std::system("command -v blender >/dev/null 2>&1"), 0) << "blender not found: run scripts/setup.sh";
  const std::string out = freshDir("blender_workout");
  const CliResult r = runPorter("plan " + std::string(PORTER_DATA_DIR) + "/scenes/workout.json --stage animate --seed 2 --out " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rep = nlohmann::json::parse(readFile(out + "/report.json"));
  const std::string script = std::string(PORTER_SOURCE_DIR) + "/tests/integration/blender_import.py";
  const std::string cmd = "cd " + out + " && blender -b --factory-startup --python-exit-code 3 --python " + script +
                          " -- animation.glb athlete.bvh blender.json > blender.log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << readFile(out + "/blender.log");
  const auto b = nlohmann::json::parse(readFile(out + "/blender.json"));
  const auto objects = b["objects"].get<std::vector<std::string>>();
  auto has = [&](const std::string& n) { return std::find(objects.begin(), objects.end(), n) != objects.end(); };
  EXPECT_TRUE(has("object"));
  EXPECT_TRUE(has("athlete/pelvis"));
  EXPECT_TRUE(has("athlete/r_hand"));
  EXPECT_TRUE(has("collision/athlete/pelvis"));
  EXPECT_GE(b["actions"].size(), 1u);
  EXPECT_EQ(b["armatures"].get<int>(), 1);
  const auto bones = b["bones"].get<std::vector<std::string>>();
  EXPECT_EQ(bones.size(), 20u);
  EXPECT_NE(std::find(bones.begin(), bones.end(), "pelvis"), bones.end());
  EXPECT_GE(b["frame_end"].get<int>() - b["frame_start"].get<int>() + 1, rep["frames"].get<int>());
}
