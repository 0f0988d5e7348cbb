// Moving motions between skeletons: joint coordinates from rotations, the mannequin's own BVH skeleton (exact
// round trips), and retargeting the CMU walking clips onto the mannequin by data/motions/cmu_joint_map.json.
#include "animation/motion/clip_analysis.hpp"
#include "animation/motion/retarget.hpp"
#include "core/character.hpp"
#include "core/error.hpp"
#include "core/kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace porter;
using namespace porter::animation;

namespace {

const std::string kData = PORTER_DATA_DIR;
const std::string kMocap = std::string(PORTER_SHARED_DIR) + "/data/mocap";
constexpr double kDeg = kPi / 180;

const Character& mannequin() {
  static const Character c = loadCharacter(kData + "/characters/mannequin.json");
  return c;
}

bool haveMocap() { return std::filesystem::exists(kMocap + "/cmu_16_15_walk.bvh"); }

// A random configuration within limits, root anywhere.
VecX randomConfiguration(const Model& m, Rng& rng) {
  VecX q = m.sample(rng);
  q.head<3>() = Vec3(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(0.5, 1.2));
  return q;
}

// Angle between the world directions from joint a to joint b of the mannequin and of the source.
double boneAngle(const Model& m, const Data& d, const char* a, const char* b, const Skeleton& sk,
                 const std::vector<Pose>& w, const char* sa, const char* sb) {
  const Vec3 dm = d.jointFrames[size_t(m.jointIndex(b))].translation() - d.jointFrames[size_t(m.jointIndex(a))].translation();
  const Vec3 ds = w[size_t(sk.find(sb))].translation() - w[size_t(sk.find(sa))].translation();
  return std::acos(std::clamp(dm.normalized().dot(ds.normalized()), -1.0, 1.0));
}

}  // namespace

TEST(Retarget, JointCoordinatesFromRotations) {
  Rng rng(11);
  for (int i = 0; i < 500; ++i) {
    const Vec3 a(rng.uniform(-kPi, kPi), rng.uniform(-1.5, 1.5), rng.uniform(-kPi, kPi));
    const Mat3 R = rpyToMatrix(a[0], a[1], a[2]);
    EXPECT_NEAR((sphericalAngles(R) - a).norm(), 0, 1e-9);
    const Vec3 axis = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized();
    const double t = rng.uniform(-3, 3);
    EXPECT_NEAR(twistAngle(Quat(Eigen::AngleAxisd(t, axis)), axis), t, 1e-9);
    // The twist of a rotation with an extra swing about a perpendicular axis keeps the twist angle.
    const Vec3 perp = axis.unitOrthogonal();
    EXPECT_NEAR(twistAngle(Quat(Eigen::AngleAxisd(0.2, perp)) * Quat(Eigen::AngleAxisd(t, axis)), axis), t, 0.05);
  }
  // Coordinates are clamped into the joint's limits.
  const Joint& knee = mannequin().model.joint(mannequin().model.jointIndex("l_knee"));
  VecX qj(1);
  jointCoordinatesFromRotation(knee, Quat(Eigen::AngleAxisd(-0.3, knee.axis)), qj);
  EXPECT_EQ(qj[0], 0);
}

TEST(Retarget, ModelSkeletonRoundTripsExactly) {
  const Character& c = mannequin();
  const ModelSkeleton sk = modelSkeleton(c.model, c.rest);
  ASSERT_EQ(int(sk.skeleton.joints.size()), c.model.numJoints());
  EXPECT_EQ(sk.skeleton.joints[0].channels.size(), 6u);
  // Its all-identity pose is the rest configuration.
  Data d(c.model);
  const Clip::Frame restFrame = frameFromConfiguration(c.model, d, sk, sk.reference);
  for (size_t j = 0; j < restFrame.rotations.size(); ++j) EXPECT_TRUE(restFrame.rotations[j].isApprox(Quat::Identity(), 1e-12));
  Rng rng(3);
  for (int i = 0; i < 200; ++i) {
    const VecX q = randomConfiguration(c.model, rng);
    const VecX back = configurationFromFrame(c.model, sk, sk.skeleton, frameFromConfiguration(c.model, d, sk, q));
    EXPECT_LT(c.model.distance(q, back), 1e-8);
    // Joint positions (body origins) agree with the model's forward kinematics.
    const std::vector<Pose> w = forwardKinematics(sk.skeleton, frameFromConfiguration(c.model, d, sk, q));
    for (int j = 0; j < c.model.numJoints(); ++j)
      EXPECT_NEAR((w[size_t(j)].translation() - d.bodyPoses[size_t(j)].translation()).norm(), 0, 1e-9);
  }
}

TEST(Retarget, ModelClipsSurviveBvh) {
  const Character& c = mannequin();
  const ModelSkeleton sk = modelSkeleton(c.model, c.rest);
  Rng rng(5);
  std::vector<VecX> qs;
  for (int i = 0; i < 10; ++i) qs.push_back(randomConfiguration(c.model, rng));
  const Clip clip = clipFromConfigurations(c.model, sk, qs, 1.0 / 30, "random");
  BvhOptions o;
  o.precision = 12;
  const Clip back = parseBvh(formatBvh(clip, o), "random.bvh");
  const std::vector<VecX> got = configurationsFromClip(c.model, sk, back);
  ASSERT_EQ(got.size(), qs.size());
  for (size_t k = 0; k < qs.size(); ++k) EXPECT_LT(c.model.distance(qs[k], got[k]), 1e-6);
}

TEST(Retarget, JointMapIsCheckedWhenRead) {
  const JointMap map = loadJointMap(kData + "/motions/cmu_joint_map.json");
  EXPECT_GE(map.joints.size(), 15u);
  const std::string bad = testing::TempDir() + "/bad_map.json";
  std::ofstream(bad) << R"({"joints": [{"target": "l_hip", "source": "lfemur"}]})";
  EXPECT_THROW(loadJointMap(bad), Error);
  std::ofstream(bad) << R"({"joints": [{"target": "l_hip", "source": "lfemur", "target_end": "l_knee"}]})";
  EXPECT_THROW(loadJointMap(bad), Error);
}

TEST(Retarget, CmuWalksOntoTheMannequin) {
  if (!haveMocap()) GTEST_SKIP() << "no shared mocap data";
  const Character& c = mannequin();
  const JointMap map = loadJointMap(kData + "/motions/cmu_joint_map.json");
  for (const char* file : {"cmu_16_15_walk.bvh", "cmu_16_21_walk_fast.bvh", "cmu_16_17_walk_turn_left_90.bvh"}) {
    const Clip src = readBvh(kMocap + "/" + file);
    const RetargetResult r = retarget(c.model, c.model.neutral(), src, map);
    ASSERT_EQ(r.frames.size(), src.frames.size()) << file;
    EXPECT_NEAR(r.rootScale, 1.048, 0.01) << file;  // mannequin leg / CMU leg (hip-knee-ankle)
    // World bone directions of thighs and shins match the capture's.
    Data d(c.model);
    double worst = 0, mean = 0;
    int count = 0;
    for (size_t k = 0; k < r.frames.size(); ++k) {
      EXPECT_TRUE(c.model.withinLimits(r.frames[k], 1e-9)) << file << " frame " << k;
      forwardKinematics(c.model, d, r.frames[k]);
      const std::vector<Pose> w = forwardKinematics(src.skeleton, src.frames[k]);
      for (const double e : {boneAngle(c.model, d, "l_hip", "l_knee", src.skeleton, w, "lfemur", "ltibia"),
                            boneAngle(c.model, d, "l_knee", "l_ankle", src.skeleton, w, "ltibia", "lfoot"),
                            boneAngle(c.model, d, "r_hip", "r_knee", src.skeleton, w, "rfemur", "rtibia"),
                            boneAngle(c.model, d, "r_knee", "r_ankle", src.skeleton, w, "rtibia", "rfoot")}) {
        worst = std::max(worst, e);
        mean += e;
        ++count;
      }
    }
    EXPECT_LT(worst, 3 * kDeg) << file;
    EXPECT_LT(mean / count, 0.5 * kDeg) << file;
    // Root speed scaled by the leg ratio, turning rate and cadence kept.
    const Clip out = clipFromConfigurations(c.model, modelSkeleton(c.model, c.rest), r.frames, r.frameTime, file);
    const ClipAnalysis a = analyzeClip(src), b = analyzeClip(out);
    EXPECT_NEAR(b.v / a.v, r.rootScale, 0.03 * r.rootScale) << file;
    EXPECT_NEAR(b.omega, a.omega, 0.02 + 0.03 * std::abs(a.omega)) << file;
    EXPECT_NEAR(b.cycle, a.cycle, 0.02) << file;
    // Feet on the floor: the lowest heel or toe of the clip touches it.
    double lowest = 1;
    for (const VecX& q : r.frames) {
      forwardKinematics(c.model, d, q);
      for (const char* f : {"l_heel", "l_toe", "r_heel", "r_toe"})
        lowest = std::min(lowest, framePose(c.model, d, c.model.frameIndex(f)).translation().z());
    }
    EXPECT_NEAR(lowest, 0, 1e-9) << file;
  }
}

TEST(Retarget, RefusesAMapThatNamesMissingJoints) {
  if (!haveMocap()) GTEST_SKIP() << "no shared mocap data";
  const Character& c = mannequin();
  JointMap map = loadJointMap(kData + "/motions/cmu_joint_map.json");
  map.joints.front().source = "no_such_joint";
  EXPECT_THROW(retarget(c.model, c.model.neutral(), readBvh(kMocap + "/cmu_16_15_walk.bvh"), map), Error);
}
