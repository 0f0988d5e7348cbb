// The mobile manipulator's analytic UR5 IK (animation/ik/robot_arm_ik): FK(IK(x)) = x with core's FK.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "animation/ik/robot_arm_ik.hpp"
#include "core/character.hpp"
#include "core/error.hpp"
#include "core/kinematics.hpp"

using namespace porter;
using namespace porter::animation;

namespace {

constexpr int kTargets = 10000;
constexpr double kTol = 1e-9;  // m and rad

const Character& robot() {
  static const Character c = loadCharacter(std::string(PORTER_DATA_DIR) + "/characters/mobile_manipulator.json");
  return c;
}

VecX randomConfig(const Model& m, Rng& rng) {
  VecX q = m.sample(rng);
  q[0] = rng.uniform(-3, 3);
  q[1] = rng.uniform(-3, 3);
  return q;
}

VecX armOf(const Model& m, const RobotArmIK& ik, const VecX& q) {
  VecX a(6);
  for (int k = 0; k < 6; ++k) a[k] = q[m.joint(ik.joints()[k]).idxQ];
  return a;
}

void setArm(const Model& m, const RobotArmIK& ik, VecX& q, const VecX& a) {
  for (int k = 0; k < 6; ++k) q[m.joint(ik.joints()[k]).idxQ] = a[k];
}

Pose effectorPose(const Model& m, int frame, const VecX& q) {
  Data d(m);
  forwardKinematics(m, d, q);
  return framePose(m, d, frame);
}

double rotationError(const Pose& a, const Pose& b) { return logSO3(a.linear().transpose() * b.linear()).norm(); }

}  // namespace

TEST(RobotArmIK, RoundTripOnRandomReachableTargets) {
  const Character& c = robot();
  const Model& m = c.model;
  const Arm& arm = c.arms[0];
  const RobotArmIK ik(m, arm);
  Rng rng(7);
  int solved = 0;
  double maxPos = 0, maxRot = 0;
  for (int i = 0; i < kTargets; ++i) {
    const VecX q = randomConfig(m, rng);
    const Pose target = effectorPose(m, arm.effector, q);
    VecX qs = q;
    setArm(m, ik, qs, armOf(m, ik, randomConfig(m, rng)));  // start elsewhere
    const VecX q0 = qs;
    const IkResult r = ik.solve(m, qs, Pose::Identity(), target);
    if (!r.ok()) continue;
    ++solved;
    const Pose got = effectorPose(m, arm.effector, qs);
    maxPos = std::max(maxPos, (got.translation() - target.translation()).norm());
    maxRot = std::max(maxRot, rotationError(got, target));
    ASSERT_TRUE(m.withinLimits(qs));
    EXPECT_EQ(qs.head(3), q0.head(3));  // the base stays
  }
  std::cout << "[ robot arm ] solved " << solved << " / " << kTargets << ", max error " << maxPos << " m, " << maxRot
            << " rad\n";
  EXPECT_EQ(solved, kTargets);
  EXPECT_LT(maxPos, kTol);
  EXPECT_LT(maxRot, kTol);
}

TEST(RobotArmIK, AllEightSolutionsCloseWithForwardKinematics) {
  const Character& c = robot();
  const Model& m = c.model;
  const Arm& arm = c.arms[0];
  const RobotArmIK ik(m, arm);
  Rng rng(8);
  int counts[9] = {};
  double maxErr = 0;
  for (int i = 0; i < 1000; ++i) {
    const VecX q = randomConfig(m, rng);
    const Pose target = effectorPose(m, arm.effector, q);
    const VecX truth = armOf(m, ik, q);
    int geometric = 0;
    const auto all = ik.solveAll(ik.armBase(m, q, Pose::Identity()), target, VecX::Zero(6), &geometric);
    // Real solutions come in pairs per branch; a branch drops out when its elbow can't reach (the UR5's limits
    // are +-2 pi and +-pi, so every real solution is within them).
    ASSERT_GE(all.size(), 1u);
    ASSERT_LE(all.size(), 8u);
    EXPECT_EQ(static_cast<int>(all.size()), geometric);
    ++counts[all.size()];
    bool foundTruth = false;
    for (const VecX& s : all) {
      VecX qs = q;
      setArm(m, ik, qs, s);
      EXPECT_TRUE(m.withinLimits(qs));
      const Pose got = effectorPose(m, arm.effector, qs);
      maxErr = std::max({maxErr, (got.translation() - target.translation()).norm(), rotationError(got, target)});
      bool same = true;
      for (int k = 0; k < 6; ++k) same = same && std::abs(wrapAngle(s[k] - truth[k])) < 1e-7;
      foundTruth = foundTruth || same;
    }
    EXPECT_TRUE(foundTruth) << "the generating configuration is one of the solutions, target " << i;
    // The eight are distinct.
    for (std::size_t a = 0; a < all.size(); ++a)
      for (std::size_t b = a + 1; b < all.size(); ++b) EXPECT_GT((all[a] - all[b]).cwiseAbs().maxCoeff(), 1e-6);
  }
  std::cout << "[ robot arm ] solutions per target:";
  for (int k = 1; k <= 8; ++k) std::cout << " " << k << ": " << counts[k];
  std::cout << "; max FK error " << maxErr << "\n";
  EXPECT_GT(counts[8], 500);
  EXPECT_LT(maxErr, kTol);
}

TEST(RobotArmIK, ChoosesTheSolutionNearestThePrevious) {
  const Character& c = robot();
  const Model& m = c.model;
  const RobotArmIK ik(m, c.arms[0]);
  Rng rng(9);
  for (int i = 0; i < 1000; ++i) {
    const VecX q = randomConfig(m, rng);
    const Pose target = effectorPose(m, c.arms[0].effector, q);
    VecX qs = q;
    setArm(m, ik, qs, VecX::Zero(6));
    IkOptions opt;
    opt.previous = armOf(m, ik, q) + VecX::Constant(6, 0.01);  // near the generating configuration
    ASSERT_TRUE(ik.solve(m, qs, Pose::Identity(), target, opt).ok());
    EXPECT_LT((armOf(m, ik, qs) - armOf(m, ik, q)).cwiseAbs().maxCoeff(), 1e-8) << i;
  }
}

TEST(RobotArmIK, UnreachableTargetsLeaveTheConfigurationAlone) {
  const Character& c = robot();
  const Model& m = c.model;
  const Arm& arm = c.arms[0];
  const RobotArmIK ik(m, arm);
  // The wrist point (axes 5 and 6 meet at wrist_3's origin) in the tool frame, from FK at rest.
  Data d(m);
  forwardKinematics(m, d, c.rest);
  const Vec3 wristInTool = framePose(m, d, arm.effector).inverse() * d.jointFrames[ik.joints()[5]].translation();
  Rng rng(10);
  for (int i = 0; i < 2000; ++i) {
    const VecX q = randomConfig(m, rng);
    const Pose base = ik.armBase(m, q, Pose::Identity());
    Pose target = Pose::Identity();
    target.linear() = rng.uniformRotation().toRotationMatrix();
    Vec3 wrist;
    if (i % 2) {
      // Too far: beyond the arm's length (0.425 + 0.392 + 0.11 shoulder offset, under 1 m to the wrist point).
      Vec3 dir(rng.normal(), rng.normal(), rng.normal());
      wrist = base * (rng.uniform(1.0, 3) * dir.normalized());
    } else {
      // Too close: the wrist point on the base axis, inside the shoulder offset's cylinder (radius 0.109 m).
      wrist = base * Vec3(rng.uniform(-0.03, 0.03), rng.uniform(-0.03, 0.03), rng.uniform(-0.3, 0.3));
    }
    target.translation() = wrist - target.linear() * wristInTool;
    VecX qs = q;
    const IkResult r = ik.solve(m, qs, Pose::Identity(), target);
    EXPECT_EQ(r.status, IkResult::OutOfReach) << i;
    EXPECT_EQ((qs - q).cwiseAbs().maxCoeff(), 0.0);
  }
}

TEST(RobotArmIK, ContinuousAlongASmoothTrajectory) {
  // The tool follows a smooth joint-space motion while the base drives; each frame solved from the last.
  // The nearest-previous rule follows the generating branch until the motion crosses a singular configuration
  // (elbow straight, or the wrist point on the shoulder cylinder), where two branches meet and either
  // continuation is smooth; there the solver may take the other one, never a jump. A jump happens only when
  // that other branch later runs into a joint limit.
  const Character& c = robot();
  const Model& m = c.model;
  const RobotArmIK ik(m, c.arms[0]);
  Rng rng(11);
  constexpr int kFrames = 500;
  double maxStep = 0;
  int frames = 0, crossings = 0, blocked = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const VecX qa = randomConfig(m, rng), qb = randomConfig(m, rng);
    VecX q = qa;
    VecX prev = armOf(m, ik, qa);
    bool tracking = true;
    for (int f = 0; f <= kFrames; ++f, ++frames) {
      const VecX qt = m.interpolate(qa, qb, 0.5 - 0.5 * std::cos(kPi * f / kFrames));
      const Pose target = effectorPose(m, c.arms[0].effector, qt);
      VecX qs = qt;
      setArm(m, ik, qs, armOf(m, ik, q));
      ASSERT_TRUE(ik.solve(m, qs, Pose::Identity(), target).ok()) << trial << " " << f;
      const VecX a = armOf(m, ik, qs);
      const double step = (a - prev).cwiseAbs().maxCoeff();
      bool atLimit = false;  // a joint limit (+-2 pi, elbow +-pi) may block the branch the arm is on
      for (int k = 0; k < 6; ++k) {
        const Joint& j = m.joint(ik.joints()[k]);
        atLimit = atLimit || prev[k] - j.lower[0] < 0.1 || j.upper[0] - prev[k] < 0.1;
      }
      if (step > 0.1 && atLimit)
        ++blocked;
      else
        maxStep = std::max(maxStep, step);
      if (tracking && (a - armOf(m, ik, qt)).cwiseAbs().maxCoeff() > 1e-6) {
        // Leaving the generating branch is allowed only where two solutions (nearly) coincide.
        const auto all = ik.solveAll(ik.armBase(m, qt, Pose::Identity()), target, a);
        double closest = 1e300;
        for (std::size_t i = 0; i < all.size(); ++i)
          for (std::size_t j = i + 1; j < all.size(); ++j)
            closest = std::min(closest, (all[i] - all[j]).cwiseAbs().maxCoeff());
        EXPECT_LT(closest, 0.1) << "trial " << trial << " frame " << f << " left its branch away from a singularity";
        tracking = false;
        ++crossings;
      }
      prev = a;
      q = qs;
    }
  }
  std::cout << "[ robot arm trajectory ] " << frames << " frames, max joint step " << maxStep << " rad, "
            << crossings << " singular crossings taken the other way, " << blocked << " jumps at a joint limit\n";
  EXPECT_LT(maxStep, 0.1);
  EXPECT_LE(blocked, crossings);
}

TEST(RobotArmIK, RefusesAModelWithoutTheUrGeometry) {
  const Character& c = robot();
  // Rebuild the robot with the elbow axis turned: axes 2, 3, 4 are no longer parallel.
  ModelBuilder b("bent_ur");
  for (int k = 0; k < c.model.numJoints(); ++k) {
    Joint j = c.model.joint(k);
    if (j.name == "elbow") j.axis = Vec3::UnitX();
    b.addJoint(j, c.model.body(k));
  }
  for (const Frame& f : c.model.frames()) b.addFrame(f);
  const Model bent = std::move(b).build();
  EXPECT_THROW(RobotArmIK(bent, c.arms[0]), Error);
  // And the mannequin's arm is not a 6R chain.
  const Character man = loadCharacter(std::string(PORTER_DATA_DIR) + "/characters/mannequin.json");
  EXPECT_THROW(RobotArmIK(man.model, man.arms[0]), Error);
}
