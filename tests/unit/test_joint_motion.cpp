// Joint speeds and accelerations per chain: known rates, wrapped angles, spherical joints by their rotation, and
// a one-frame jump flagged as a pop.
#include "animation/joint_motion.hpp"
#include "core/error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace porter;
using namespace porter::animation;

namespace {

const std::string kData = PORTER_DATA_DIR;

const Character& mannequin() {
  static const Character c = loadCharacter(kData + "/characters/mannequin.json");
  return c;
}

int coordinateOf(const Model& m, const std::string& joint, int i = 0) { return m.joint(m.jointIndex(joint)).idxQ + i; }

// The rest pose for n frames, with joint `name`'s coordinate i moving at `rate` rad per frame.
std::vector<VecX> ramp(const std::string& name, int i, double rate, int n = 50) {
  const Character& c = mannequin();
  std::vector<VecX> frames(size_t(n), c.rest);
  for (int k = 0; k < n; ++k) frames[size_t(k)][coordinateOf(c.model, name, i)] += rate * k;
  return frames;
}

}  // namespace

TEST(JointMotion, AStillAnimationDoesNotMove) {
  const JointMotion m = measureJointMotion(mannequin().model, std::vector<VecX>(10, mannequin().rest), 25);
  for (const ChainPeak& p : m) {
    EXPECT_EQ(p.maxSpeed, 0.0);
    EXPECT_EQ(p.maxAcceleration, 0.0);
  }
  EXPECT_GE(m[size_t(DofGroup::Locomotion)].speedJoint, 0);
}

TEST(JointMotion, ASteadyTurnHasItsRateAndNoAcceleration) {
  const Model& model = mannequin().model;
  const JointMotion m = measureJointMotion(model, ramp("l_knee", 0, 0.01), 25);
  const ChainPeak& legs = m[size_t(DofGroup::Locomotion)];
  EXPECT_NEAR(legs.maxSpeed, 0.25, 1e-9);
  EXPECT_EQ(model.joint(legs.speedJoint).name, "l_knee");
  EXPECT_LT(legs.maxAcceleration, 1e-6);
  EXPECT_EQ(m[size_t(DofGroup::Grasp)].maxSpeed, 0.0);
  // A spherical joint's speed is its rotation's, whichever Euler axis turns.
  for (int i = 0; i < 3; ++i) {
    const ChainPeak trunk = measureJointMotion(model, ramp("lumbar", i, 0.004), 30)[size_t(DofGroup::Adaptability)];
    EXPECT_NEAR(trunk.maxSpeed, 0.12, 1e-3) << "axis " << i;
    EXPECT_EQ(model.joint(trunk.speedJoint).name, "lumbar");
  }
}

TEST(JointMotion, AnglesAreWrapped) {
  // A revolute angle stepping from 3.1 to -3.1 rad turns 0.083 rad, not 6.2.
  ModelBuilder b("hinge");
  Joint j;
  j.name = "hinge";
  j.type = JointType::Revolute;
  j.group = DofGroup::Grasp;
  j.lower = VecX::Constant(1, -std::numeric_limits<double>::infinity());
  j.upper = VecX::Constant(1, std::numeric_limits<double>::infinity());
  b.addJoint(j, Body{"link", {}, {}});
  const Model m = std::move(b).build();
  std::vector<VecX> frames = {VecX::Constant(1, 3.1), VecX::Constant(1, -3.1)};
  EXPECT_NEAR(measureJointMotion(m, frames, 10)[size_t(DofGroup::Grasp)].maxSpeed, 10 * (2 * kPi - 6.2), 1e-9);
}

TEST(JointMotion, AOneFrameJumpIsAPop) {
  const Character& c = mannequin();
  // A walk-like swing of the right elbow, 1.5 rad/s at most, with one frame offset by 0.5 rad.
  std::vector<VecX> frames(75, c.rest);
  const int e = coordinateOf(c.model, "r_elbow");
  for (int k = 0; k < 75; ++k) frames[size_t(k)][e] += 0.3 * std::sin(k / 5.0);
  const double fps = 25;
  const ChainPeak smooth = measureJointMotion(c.model, frames, fps)[size_t(DofGroup::Grasp)];
  EXPECT_LT(smooth.maxSpeed, magic::kPopSpeed);
  frames[40][e] += 0.5;
  const ChainPeak popped = measureJointMotion(c.model, frames, fps)[size_t(DofGroup::Grasp)];
  EXPECT_GT(popped.maxSpeed, magic::kPopSpeed);
  EXPECT_EQ(c.model.joint(popped.speedJoint).name, "r_elbow");
  EXPECT_TRUE(popped.speedFrame == 40 || popped.speedFrame == 41);
  EXPECT_EQ(popped.accelerationFrame, 40);
  EXPECT_GT(popped.maxAcceleration, 2 * 0.5 * fps * fps * 0.9);
}

TEST(JointMotion, BadInputIsRefused) {
  const Model& m = mannequin().model;
  EXPECT_THROW(measureJointMotion(m, std::vector<VecX>(3, mannequin().rest), 0), Error);
  EXPECT_THROW(measureJointMotion(m, std::vector<VecX>(3, VecX::Zero(4)), 25), Error);
}
