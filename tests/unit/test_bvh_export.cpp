// BVH export of mannequins: the clip's FK equals Porter's FK, the rest skeleton is upright, and a written file
// read back with readBvh gives the same joint positions within 1 mm.
#include "animation/export/bvh_export.hpp"
#include "core/error.hpp"
#include "core/kinematics.hpp"
#include "export_test_scene.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

using namespace porter;
using namespace porter::animation;

namespace {

class BvhExport : public ::testing::Test {
protected:
  Scene scene = porter::testing::exportTestScene();
  Animation anim = porter::testing::exportTestAnimation(scene, 12, 3);
  const Model& model() const { return scene.characters[0].character->model; }
};

// Worst distance between the clip's joints and Porter's body origins, over every frame.
double worstPositionError(const Scene& scene, const Animation& anim, const Clip& clip) {
  double worst = 0;
  const Model& m = scene.characters[0].character->model;
  for (int k = 0; k < anim.numFrames(); ++k) {
    const auto porterPoses = bodyPoses(scene, anim, 0, k);
    const auto bvhPoses = animation::forwardKinematics(clip.skeleton, clip.frames.at(k));
    for (int b = 0; b < m.numBodies(); ++b) {
      const int j = clip.skeleton.find(m.body(b).name);
      EXPECT_GE(j, 0) << m.body(b).name;
      if (j < 0) continue;
      worst = std::max(worst, (bvhPoses[j].translation() - porterPoses[b].translation()).norm());
    }
  }
  return worst;
}

TEST_F(BvhExport, ClipHasOneJointPerBodyAndPorterFk) {
  const Clip clip = mannequinClip(scene, anim, 0);
  const Model& m = model();
  ASSERT_EQ(clip.skeleton.joints.size(), std::size_t(m.numBodies()));
  ASSERT_EQ(clip.frames.size(), std::size_t(anim.numFrames()));
  EXPECT_NEAR(clip.frameTime, 1 / anim.fps, 1e-12);
  EXPECT_EQ(clip.name, "alice");
  EXPECT_EQ(clip.skeleton.joints[0].channels.size(), 6u);
  for (int b = 0; b < m.numBodies(); ++b) {
    EXPECT_EQ(clip.skeleton.joints[b].name, m.body(b).name);
    EXPECT_EQ(clip.skeleton.joints[b].parent, m.joint(b).parent);
    if (b > 0) {
      EXPECT_EQ(clip.skeleton.joints[b].channels.size(), 3u);
    }
  }
  EXPECT_LT(worstPositionError(scene, anim, clip), 1e-9);

  // Orientations: the BVH frame is the body frame turned by its neutral world rotation.
  Data neutral(m);
  porter::forwardKinematics(m, neutral, m.neutral());
  for (int k = 0; k < anim.numFrames(); k += 5) {
    const auto porterPoses = bodyPoses(scene, anim, 0, k);
    const auto bvhPoses = animation::forwardKinematics(clip.skeleton, clip.frames[k]);
    for (int b = 0; b < m.numBodies(); ++b)
      EXPECT_LT((bvhPoses[b].linear() - porterPoses[b].linear() * neutral.bodyPoses[b].linear().transpose()).norm(),
                1e-9);
  }
}

TEST_F(BvhExport, RestSkeletonStandsUpright) {
  const Clip clip = mannequinClip(scene, anim, 0);
  const Skeleton& s = clip.skeleton;
  // With every rotation zero the limbs hang down and the spine goes up: offsets are in world axes at neutral.
  for (const char* limb : {"l_forearm", "r_forearm", "l_shin", "r_shin", "l_hand", "r_foot"}) {
    const int j = s.find(limb);
    ASSERT_GE(j, 0) << limb;
    EXPECT_LT(s.joints[j].offset.normalized().z(), -0.999) << limb;
  }
  for (const char* spine : {"lumbar", "abdomen", "thorax", "neck", "head"})
    EXPECT_GT(s.joints[s.find(spine)].offset.normalized().z(), 0.999) << spine;
  EXPECT_NEAR(s.joints[0].offset.z(), scene.characters[0].character->rootHeight(), 1e-12);
  EXPECT_FALSE(s.joints[s.find("l_hand")].endSites.empty()) << "the grip frame ends the hand";
  EXPECT_TRUE(s.joints[s.find("l_forearm")].endSites.empty());
}

TEST_F(BvhExport, RoundTripThroughAFileWithinOneMillimetre) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("porter_bvh_export_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const auto written = exportBvh(scene, anim, dir.string());
  ASSERT_EQ(written.size(), 1u) << "the robot is skipped";
  EXPECT_EQ(std::filesystem::path(written[0]).filename(), "alice.bvh");
  const Clip back = readBvh(written[0]);
  ASSERT_EQ(back.frames.size(), std::size_t(anim.numFrames()));
  EXPECT_NEAR(back.frameTime, 1 / anim.fps, 1e-9);
  EXPECT_LT(worstPositionError(scene, anim, back), 1e-3);

  // Z-up metres too.
  BvhOptions zUp;
  zUp.up = Axis::PosZ;
  zUp.unitScale = 1;
  const auto again = exportBvh(scene, anim, dir.string(), zUp);
  EXPECT_LT(worstPositionError(scene, anim, readBvh(again[0], zUp)), 1e-3);
  std::filesystem::remove_all(dir);
}

TEST_F(BvhExport, RejectsWhatItCannotWrite) {
  EXPECT_THROW(mannequinClip(scene, anim, 5), Error);
  Animation bad = anim;
  bad.characters[0][1].conservativeResize(4);
  EXPECT_THROW(mannequinClip(scene, bad, 0), Error);
  bad = anim;
  bad.characters[0].pop_back();
  EXPECT_THROW(mannequinClip(scene, bad, 0), Error);
  // The robot's planar base is fine as a root; its revolute arm too: only a prismatic joint would not be.
  EXPECT_NO_THROW(mannequinClip(scene, anim, 1));
}

}  // namespace
