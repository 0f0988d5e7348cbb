#include <gtest/gtest.h>

#include "core/character.hpp"
#include "core/kinematics.hpp"

using namespace porter;

namespace {

// A two-link planar arm on a revolute base: easy to compute by hand.
Model twoLink(double l1, double l2) {
  ModelBuilder b("two_link");
  Joint j0;
  j0.name = "j0";
  j0.type = JointType::Revolute;
  j0.axis = Vec3::UnitZ();
  b.addJoint(j0, Body{"link0", {}, {}});
  Joint j1 = j0;
  j1.name = "j1";
  j1.parent = 0;
  j1.placement = makePose(Vec3(l1, 0, 0));
  b.addJoint(j1, Body{"link1", {}, {}});
  b.addFrame(Frame{"tip", 1, makePose(Vec3(l2, 0, 0))});
  return std::move(b).build();
}

// Finite-difference check of the Jacobian of a point on `body` along every velocity direction.
void checkJacobian(const Model& m, const VecX& q, int body, const Vec3& point) {
  Data d(m);
  forwardKinematics(m, d, q);
  const auto J = jacobian(m, d, q, body, point);
  const Pose p0 = d.bodyPoses[body];
  const double h = 1e-6;
  for (int iv = 0; iv < m.nv(); ++iv) {
    VecX dv = VecX::Zero(m.nv());
    dv[iv] = h;
    Data d1(m);
    forwardKinematics(m, d1, m.integrate(q, dv));
    const Pose p1 = d1.bodyPoses[body];
    const Vec3 lin = (p1 * point - p0 * point) / h;
    const Vec3 ang = logSO3(p1.linear() * p0.linear().transpose()) / h;
    EXPECT_NEAR((lin - J.block<3, 1>(0, iv)).norm(), 0, 1e-4) << "linear column " << iv;
    EXPECT_NEAR((ang - J.block<3, 1>(3, iv)).norm(), 0, 1e-4) << "angular column " << iv;
  }
}

}  // namespace

TEST(Kinematics, TwoLinkArmByHand) {
  const Model m = twoLink(0.5, 0.3);
  Data d(m);
  VecX q(2);
  q << kPi / 2, -kPi / 2;
  forwardKinematics(m, d, q);
  const Pose tip = framePose(m, d, m.frameIndex("tip"));
  EXPECT_TRUE(tip.translation().isApprox(Vec3(0.3, 0.5, 0), 1e-12));
  EXPECT_TRUE(d.bodyPoses[1].translation().isApprox(Vec3(0, 0.5, 0), 1e-12));
  q << kPi / 6, kPi / 3;  // tip = l1 (cos30, sin30) + l2 (cos90, sin90)
  forwardKinematics(m, d, q);
  EXPECT_TRUE(framePose(m, d, 0).translation().isApprox(
      Vec3(0.5 * std::cos(kPi / 6), 0.5 * std::sin(kPi / 6) + 0.3, 0), 1e-12));
}

TEST(Kinematics, BasePoseMovesEverything) {
  const Model m = twoLink(1, 1);
  Data d(m);
  const VecX q = VecX::Zero(2);
  forwardKinematics(m, d, q, makePose(Vec3(1, 2, 3), 0, 0, kPi / 2));
  EXPECT_TRUE(framePose(m, d, 0).translation().isApprox(Vec3(1, 4, 3), 1e-12));
}

TEST(Kinematics, JacobianMatchesFiniteDifferencesOnTwoLink) {
  const Model m = twoLink(0.5, 0.3);
  VecX q(2);
  q << 0.3, -0.8;
  checkJacobian(m, q, 1, Vec3(0.3, 0, 0));
}

TEST(Kinematics, JacobianMatchesFiniteDifferencesOnEveryJointKind) {
  // A chain using all five kinds: free-flyer, spherical, revolute, prismatic, then a planar branch.
  ModelBuilder b("all_kinds");
  Joint ff;
  ff.name = "root";
  ff.type = JointType::FreeFlyer;
  b.addJoint(ff, Body{"b0", {}, {}});
  Joint sp;
  sp.name = "sph";
  sp.type = JointType::Spherical;
  sp.parent = 0;
  sp.placement = makePose(Vec3(0.1, 0.2, 0.3), 0.1, 0.2, 0.3);
  b.addJoint(sp, Body{"b1", {}, {}});
  Joint rv;
  rv.name = "rev";
  rv.type = JointType::Revolute;
  rv.parent = 1;
  rv.axis = Vec3(0.3, -0.2, 1).normalized();
  rv.placement = makePose(Vec3(0.4, 0, 0));
  b.addJoint(rv, Body{"b2", {}, {}});
  Joint pr;
  pr.name = "pri";
  pr.type = JointType::Prismatic;
  pr.parent = 2;
  pr.axis = Vec3(1, 1, 0).normalized();
  pr.placement = makePose(Vec3(0, 0.3, 0), 0.5, 0, 0);
  b.addJoint(pr, Body{"b3", {}, {}});
  Joint pl;
  pl.name = "pla";
  pl.type = JointType::Planar;
  pl.parent = 1;
  pl.placement = makePose(Vec3(0, 0, 0.2), 0.3, 0, 0);
  b.addJoint(pl, Body{"b4", {}, {}});
  const Model m = std::move(b).build();
  EXPECT_EQ(m.nq(), 7 + 3 + 1 + 1 + 3);
  EXPECT_EQ(m.nv(), 6 + 3 + 1 + 1 + 3);
  Rng rng(5);
  for (int trial = 0; trial < 5; ++trial) {
    VecX q = m.neutral();
    const VecX s = m.sample(rng);
    q = s;
    q.segment(7, 3) = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));  // away from Euler lock
    checkJacobian(m, q, 3, Vec3(0.05, -0.1, 0.2));
    checkJacobian(m, q, 4, Vec3(0.1, 0.1, 0.1));
  }
}

TEST(Kinematics, MannequinJacobianAtHand) {
  const Character c = loadBuiltinCharacter("mannequin");
  Rng rng(9);
  VecX q = c.rest;
  // Perturb every joint a little within limits.
  for (int trial = 0; trial < 3; ++trial) {
    VecX s = c.model.sample(rng);
    q = c.model.interpolate(c.rest, s, 0.3);
    checkJacobian(c.model, q, c.model.bodyIndex("l_hand"), Vec3(0.07, 0, -0.015));
  }
}

TEST(Kinematics, ChainOnlyGivesTheSamePosesToTheBit) {
  const Character c = loadBuiltinCharacter("mannequin");
  Rng rng(4);
  const VecX q = c.model.interpolate(c.rest, c.model.sample(rng), 0.5);
  Data full(c.model), part(c.model);
  forwardKinematics(c.model, full, q);
  const int hand = c.model.bodyIndex("r_hand");
  const std::vector<int> chain = c.model.chainTo(hand);
  forwardKinematics(c.model, part, q, chain);
  for (int k : chain) {
    EXPECT_TRUE(part.bodyPoses[k].matrix() == full.bodyPoses[k].matrix()) << k;
    EXPECT_TRUE(part.jointFrames[k].matrix() == full.jointFrames[k].matrix()) << k;
  }
  EXPECT_TRUE(part.bodyPoses[c.model.bodyIndex("l_hand")].isApprox(Pose::Identity(), 0));  // not on the chain
}
