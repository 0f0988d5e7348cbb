// URDF characters through the plugin: the shared UR5 on Porter's planar base is a robot whose arm the analytic
// 6R IK fits and the numerical IK also solves; an arm of another geometry falls to the numerical IK; a scene
// with the URDF robot in place of the built-in one plans.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "animation/ik/numeric_arm_ik.hpp"
#include "animation/ik/robot_arm_ik.hpp"
#include "core/character_loader.hpp"
#include "core/error.hpp"
#include "core/kinematics.hpp"
#include "core/scene_json.hpp"
#include "planner/path_planning.hpp"
#include "plugins/host/plugin_loader.hpp"

using namespace porter;
namespace fs = std::filesystem;

namespace {

const std::string kUr5 = std::string(PORTER_SHARED_DIR) + "/data/robots/ur5/ur5_robot.urdf";

class UrdfCharacter : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    const plugins::PluginRecord r = plugins::loadPlugin(std::string(PORTER_PLUGIN_DIR) + "/urdf_character.so");
    ASSERT_TRUE(r.loaded) << r.error;
    ASSERT_EQ(r.characterLoaders, std::vector<std::string>{".urdf"});
  }
  void SetUp() override {
    if (!fs::exists(kUr5)) GTEST_SKIP() << "no shared data at " << kUr5;
  }
};

/// A reachable grasp frame: the effector of a random arm configuration (the base at `base`).
Pose reachableTarget(const Character& c, Rng& rng, const VecX& q0, VecX& qTrue) {
  qTrue = q0;
  for (int j : c.arms[0].joints) qTrue[c.model.joint(j).idxQ] = rng.uniform(-2.5, 2.5);
  Data d(c.model);
  forwardKinematics(c.model, d, qTrue);
  return framePose(c.model, d, c.arms[0].effector);
}

Pose effectorAt(const Character& c, const VecX& q) {
  Data d(c.model);
  forwardKinematics(c.model, d, q);
  return framePose(c.model, d, c.arms[0].effector);
}

}  // namespace

TEST_F(UrdfCharacter, Ur5OnThePlanarBaseIsARobotWithOneArm) {
  const Character c = loadCharacter(kUr5);
  EXPECT_EQ(c.kind, CharacterKind::Robot);
  EXPECT_EQ(c.name, "urdf:ur5");
  EXPECT_EQ(c.model.nv(), 9);  // planar base + 6 arm joints
  EXPECT_EQ(c.model.joint(0).type, JointType::Planar);
  ASSERT_EQ(c.arms.size(), 1u);
  EXPECT_EQ(c.arms[0].joints.size(), 6u);
  EXPECT_GT(c.model.frameIndex("tool0"), 0);
  // Collision meshes on every arm body; the visual ones (COLLADA) too.
  for (int j : c.arms[0].joints) {
    EXPECT_FALSE(c.model.body(j).collision.empty()) << c.model.body(j).name;
    EXPECT_FALSE(c.model.body(j).visual.empty()) << c.model.body(j).name;
  }
  // The same arm as the built-in mobile manipulator (built from the same UR5 numbers): same shoulder, a similar shell.
  const Character mm = loadBuiltinCharacter("mobile_manipulator");
  EXPECT_TRUE(c.arms[0].shoulderInBase.isApprox(mm.arms[0].shoulderInBase, 1e-6))
      << c.arms[0].shoulderInBase.transpose() << " vs " << mm.arms[0].shoulderInBase.transpose();
  EXPECT_GT(c.arms[0].maxReach, 0.6);
  EXPECT_LT(c.arms[0].maxReach, 1.0);
  EXPECT_LT(c.arms[0].minReach, c.arms[0].maxReach);
  EXPECT_GT(c.height, 0.9);
  EXPECT_THROW(loadCharacter(kUr5, 1.8), Error);  // a robot is not rescaled
}

TEST_F(UrdfCharacter, Ur5ReachesGraspFramesWithTheAnalyticAndTheNumericalIk) {
  const Character c = loadCharacter(kUr5);
  const animation::RobotArmIK analytic(c.model, c.arms[0]);  // the UR geometry fits: no throw
  const animation::NumericArmIK numeric(c.model, c.arms[0]);
  Rng rng(5);
  int okA = 0, okN = 0;
  for (int i = 0; i < 50; ++i) {
    VecX truth;
    const Pose target = reachableTarget(c, rng, c.rest, truth);
    VecX qa = c.rest, qn = c.rest;
    if (analytic.solve(c.model, qa, Pose::Identity(), target).ok()) {
      ++okA;
      const Pose got = effectorAt(c, qa);
      EXPECT_LT((got.translation() - target.translation()).norm(), 1e-6);
      EXPECT_LT((got.linear() - target.linear()).norm(), 1e-6);
    }
    if (numeric.solve(c.model, qn, Pose::Identity(), target).ok()) {
      ++okN;
      const Pose got = effectorAt(c, qn);
      EXPECT_LT((got.translation() - target.translation()).norm(), 1e-6);
      EXPECT_LT((got.linear() - target.linear()).norm(), 1e-6);
    }
  }
  EXPECT_GE(okA, 48);
  EXPECT_GE(okN, 45);
  // Out of reach: refused, configuration untouched.
  VecX q = c.rest;
  EXPECT_FALSE(numeric.solve(c.model, q, Pose::Identity(), makePose(Vec3(5, 0, 1))).ok());
  EXPECT_TRUE(q.isApprox(c.rest));
}

TEST_F(UrdfCharacter, AnArmOfAnotherGeometryFallsToTheNumericalIk) {
  // Three revolute joints about x, y, z meeting nowhere: not the UR family.
  const fs::path d = fs::temp_directory_path() / ("porter_urdf_arm_" + std::to_string(::getpid()));
  fs::create_directories(d);
  std::ofstream(d / "odd.urdf") << R"(<robot name="odd">
  <link name="b"/><link name="l1"/><link name="l2"/><link name="l3"/><link name="l4"/><link name="l5"/><link name="l6"/>
  <joint name="j1" type="revolute"><parent link="b"/><child link="l1"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="-3" upper="3"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0.05 0 0.2"/><axis xyz="1 0 0"/><limit lower="-3" upper="3"/></joint>
  <joint name="j3" type="revolute"><parent link="l2"/><child link="l3"/><origin xyz="0 0.3 0.1"/><axis xyz="0 1 0"/><limit lower="-3" upper="3"/></joint>
  <joint name="j4" type="revolute"><parent link="l3"/><child link="l4"/><origin xyz="0.25 0 0"/><axis xyz="1 0 0"/><limit lower="-3" upper="3"/></joint>
  <joint name="j5" type="revolute"><parent link="l4"/><child link="l5"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="-3" upper="3"/></joint>
  <joint name="j6" type="continuous"><parent link="l5"/><child link="l6"/><origin xyz="0.05 0.05 0"/><axis xyz="0 1 0"/></joint>
</robot>)";
  const Character c = loadCharacter((d / "odd.urdf").string());
  EXPECT_THROW(animation::RobotArmIK(c.model, c.arms[0]), Error);
  const animation::NumericArmIK numeric(c.model, c.arms[0]);
  Rng rng(3);
  int ok = 0;
  for (int i = 0; i < 30; ++i) {
    VecX truth;
    const Pose target = reachableTarget(c, rng, c.rest, truth);
    VecX q = c.rest;
    if (!numeric.solve(c.model, q, Pose::Identity(), target).ok()) continue;
    ++ok;
    EXPECT_LT((effectorAt(c, q).translation() - target.translation()).norm(), 1e-6);
  }
  EXPECT_GE(ok, 25);
}

TEST_F(UrdfCharacter, SceneWithTheUrdfRobotInPlaceOfTheBuiltinPlans) {
  // The workout scene's robot becomes the URDF UR5; the rest of the scene is unchanged.
  nlohmann::json j = nlohmann::json::parse(std::ifstream(std::string(PORTER_DATA_DIR) + "/scenes/workout.json"));
  int swapped = 0;
  for (auto& ch : j["characters"])
    if (ch["type"] == "mobile_manipulator") ch["type"] = kUr5, ++swapped;
  ASSERT_GT(swapped, 0);
  const fs::path out = fs::temp_directory_path() / ("porter_urdf_scene_" + std::to_string(::getpid()) + ".json");
  std::ofstream(out) << j.dump(2);
  const Scene s = loadScene(out.string());
  bool found = false;
  for (const auto& ci : s.characters) found |= ci.character->name == "urdf:ur5";
  ASSERT_TRUE(found);
  planner::PathPlanningOptions o;
  o.seed = 2;
  planner::PathPlanning plan(s, o);
  plan.learn();
  EXPECT_TRUE(plan.computePath()) << plan.reason();
}
