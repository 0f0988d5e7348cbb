// The mannequin's analytic arm IK (animation/ik/human_arm_ik): FK(IK(x)) = x with core's forward kinematics.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <limits>
#include <optional>
#include <vector>

#include "animation/ik/human_arm_ik.hpp"
#include "animation/ik/ik_math.hpp"
#include "core/character.hpp"
#include "core/error.hpp"
#include "core/kinematics.hpp"

using namespace porter;
using namespace porter::animation;

namespace {

constexpr int kTargets = 10000;
constexpr double kTol = 1e-9;  // m and rad

const Character& mannequin() {
  static const Character c = loadCharacter(std::string(PORTER_DATA_DIR) + "/characters/mannequin.json");
  return c;
}

// A random whole-body configuration within limits, the root near the origin (metre-scale coordinates).
VecX randomBody(const Model& m, Rng& rng) {
  VecX q = m.sample(rng);
  for (int i = 0; i < 3; ++i) q[i] = rng.uniform(-3, 3);
  return q;
}

void armSegments(const Model& m, const HumanArmIK& ik, VecX& q, const VecX& arm) {
  const auto& js = ik.joints();
  q.segment(m.joint(js[0]).idxQ, 3) = arm.segment(0, 3);
  q[m.joint(js[1]).idxQ] = arm[3];
  q.segment(m.joint(js[2]).idxQ, 3) = arm.segment(4, 3);
}

VecX armOf(const Model& m, const HumanArmIK& ik, const VecX& q) {
  const auto& js = ik.joints();
  VecX a(7);
  a << q.segment(m.joint(js[0]).idxQ, 3), q.segment(m.joint(js[1]).idxQ, 1), q.segment(m.joint(js[2]).idxQ, 3);
  return a;
}

Pose effectorPose(const Model& m, int frame, const VecX& q, const Pose& base) {
  Data d(m);
  forwardKinematics(m, d, q, base);
  return framePose(m, d, frame);
}

double rotationError(const Pose& a, const Pose& b) { return logSO3(a.linear().transpose() * b.linear()).norm(); }

}  // namespace

TEST(HumanArmIK, RoundTripOnRandomReachableTargets) {
  const Character& c = mannequin();
  const Model& m = c.model;
  for (const Arm& arm : c.arms) {
    const HumanArmIK ik(m, arm);
    Rng rng(arm.name == "left" ? 11 : 12);
    int solved = 0;
    double maxPos = 0, maxRot = 0;
    for (int i = 0; i < kTargets; ++i) {
      const Pose base = makePose(Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), 0), 0, 0, rng.uniform(-kPi, kPi));
      VecX q = randomBody(m, rng);
      const Pose target = effectorPose(m, arm.effector, q, base);
      // Start from other arm angles: nothing of the answer may leak in.
      VecX q0 = q;
      armSegments(m, ik, q0, armOf(m, ik, randomBody(m, rng)));
      VecX qs = q0;
      const IkResult r = ik.solve(m, qs, base, target);
      if (!r.ok()) continue;
      ++solved;
      const Pose got = effectorPose(m, arm.effector, qs, base);
      maxPos = std::max(maxPos, (got.translation() - target.translation()).norm());
      maxRot = std::max(maxRot, rotationError(got, target));
      ASSERT_TRUE(m.withinLimits(qs)) << arm.name << " target " << i;
      // Only the arm's seven angles change.
      VecX diff = qs - q0;
      armSegments(m, ik, diff, VecX::Zero(7));
      ASSERT_EQ(diff.cwiseAbs().maxCoeff(), 0.0);
    }
    std::cout << "[ human arm " << arm.name << " ] solved " << solved << " / " << kTargets << ", max error "
              << maxPos << " m, " << maxRot << " rad\n";
    EXPECT_EQ(solved, kTargets) << arm.name;
    EXPECT_LT(maxPos, kTol);
    EXPECT_LT(maxRot, kTol);
  }
}

TEST(HumanArmIK, ScaledMannequinRoundTrip) {
  const Character c = loadCharacter(std::string(PORTER_DATA_DIR) + "/characters/mannequin.json", 1.55);
  const Model& m = c.model;
  const HumanArmIK ik(m, c.arms[1]);
  Rng rng(5);
  for (int i = 0; i < 500; ++i) {
    VecX q = randomBody(m, rng);
    const Pose target = effectorPose(m, c.arms[1].effector, q, Pose::Identity());
    VecX qs = q;
    armSegments(m, ik, qs, VecX::Zero(7));
    ASSERT_TRUE(ik.solve(m, qs, Pose::Identity(), target).ok());
    const Pose got = effectorPose(m, c.arms[1].effector, qs, Pose::Identity());
    EXPECT_LT((got.translation() - target.translation()).norm(), kTol);
    EXPECT_LT(rotationError(got, target), kTol);
  }
}

TEST(HumanArmIK, UnreachableTargetsLeaveTheConfigurationAlone) {
  const Character& c = mannequin();
  const Model& m = c.model;
  for (const Arm& arm : c.arms) {
    const HumanArmIK ik(m, arm);
    const Pose gripInHand = m.frames()[arm.effector].placement;
    Rng rng(21);
    for (int i = 0; i < 2000; ++i) {
      VecX q = randomBody(m, rng);
      const Pose sf = ik.shoulderFrame(m, q, Pose::Identity());
      Vec3 dir(rng.normal(), rng.normal(), rng.normal());
      dir.normalize();
      // Too far (beyond full stretch) or too close (inside what the elbow's flexion limit allows).
      const double dist = i % 2 ? ik.maxWristDistance() * rng.uniform(1.0001, 2) : ik.minWristDistance() * rng.uniform(0, 0.9999);
      Pose hand = Pose::Identity();
      hand.linear() = rng.uniformRotation().toRotationMatrix();
      hand.translation() = sf * (dist * dir);
      const Pose target = hand * gripInHand;
      VecX qs = q;
      const IkResult r = ik.solve(m, qs, Pose::Identity(), target);
      EXPECT_EQ(r.status, IkResult::OutOfReach) << arm.name << " distance " << dist;
      EXPECT_EQ((qs - q).cwiseAbs().maxCoeff(), 0.0);
    }
  }
}

TEST(HumanArmIK, EveryAnswerIsRightOrRefused) {
  // Targets in the reachable distance band with arbitrary hand orientations: many break the wrist or shoulder
  // limits. Each answer is either exact and within limits, or a refusal that leaves q alone.
  const Character& c = mannequin();
  const Model& m = c.model;
  const Arm& arm = c.arms[0];
  const HumanArmIK ik(m, arm);
  const Pose gripInHand = m.frames()[arm.effector].placement;
  Rng rng(31);
  int ok = 0, limits = 0;
  for (int i = 0; i < 5000; ++i) {
    VecX q = c.rest;
    const Pose sf = ik.shoulderFrame(m, q, Pose::Identity());
    Vec3 dir(rng.normal(), rng.normal(), rng.normal());
    Pose hand = Pose::Identity();
    hand.linear() = rng.uniformRotation().toRotationMatrix();
    hand.translation() = sf * (rng.uniform(ik.minWristDistance(), ik.maxWristDistance()) * dir.normalized());
    const Pose target = hand * gripInHand;
    VecX qs = q;
    const IkResult r = ik.solve(m, qs, Pose::Identity(), target);
    ASSERT_NE(r.status, IkResult::OutOfReach);
    if (r.ok()) {
      ++ok;
      const Pose got = effectorPose(m, arm.effector, qs, Pose::Identity());
      EXPECT_LT((got.translation() - target.translation()).norm(), kTol);
      EXPECT_LT(rotationError(got, target), kTol);
      EXPECT_TRUE(m.withinLimits(qs));
    } else {
      ++limits;
      EXPECT_EQ((qs - q).cwiseAbs().maxCoeff(), 0.0);
    }
  }
  std::cout << "[ human arm, random hand orientations ] ok " << ok << ", joint limits " << limits << "\n";
  EXPECT_GT(ok, 0);
  EXPECT_GT(limits, 0);
}

TEST(HumanArmIK, ReachableAgreesWithSolve) {
  // The planner's cheap test (the comfort swivel first, then the arcs between limit roots until one is
  // feasible) says yes exactly when the full solve succeeds and when swivelIntervals (every arc classified)
  // finds an interval. Targets: arbitrary ones in and beyond the reach shell, of which many break a limit or
  // are out of reach, and poses of random arms moved off by up to 0.6 rad and 5 cm (many just beyond a limit).
  const Character& c = mannequin();
  const Model& m = c.model;
  for (const Arm& arm : c.arms) {
    const HumanArmIK ik(m, arm);
    const Pose rest = ik.shoulderFrame(m, c.rest, Pose::Identity());
    Rng rng(arm.name == "left" ? 41 : 42);
    int yes = 0, no = 0;
    for (int i = 0; i < 20000; ++i) {
      Pose sf = rest, target = Pose::Identity();
      if (i % 2 == 0) {
        target.linear() = rng.uniformRotation().toRotationMatrix();
        const Vec3 dir(rng.normal(), rng.normal(), rng.normal());
        target.translation() = sf * (rng.uniform(0.5 * ik.minWristDistance(), 1.1 * ik.maxWristDistance()) * dir.normalized());
      } else {
        const VecX q = randomBody(m, rng);
        sf = ik.shoulderFrame(m, q, Pose::Identity());
        target = effectorPose(m, arm.effector, q, Pose::Identity());
        const Vec3 axis = Vec3(rng.normal(), rng.normal(), rng.normal()).normalized();
        target.linear() = Eigen::AngleAxisd(rng.uniform(0, 0.6), axis).toRotationMatrix() * target.linear();
        target.translation() += 0.05 * rng.uniform(0, 1) * Vec3(rng.normal(), rng.normal(), rng.normal()).normalized();
      }
      VecX armAngles;
      const bool solved = ik.solveArm(sf, target, armAngles).ok();
      ASSERT_EQ(ik.reachable(sf, target), solved) << arm.name << " target " << i;
      ASSERT_EQ(!ik.swivelIntervals(sf, target).empty(), solved) << arm.name << " target " << i;
      (solved ? yes : no) += 1;
    }
    EXPECT_GT(yes, 4000) << arm.name;
    EXPECT_GT(no, 4000) << arm.name;
  }
}

TEST(HumanArmIK, SwivelParameterisesTheSolutions) {
  // The swivel of a configuration, fed back, gives back that configuration (the closed form is exact for
  // every phi, not just the chosen one).
  const Character& c = mannequin();
  const Model& m = c.model;
  for (const Arm& arm : c.arms) {
    const HumanArmIK ik(m, arm);
    Rng rng(41);
    for (int i = 0; i < 2000; ++i) {
      VecX q = randomBody(m, rng);
      const Pose target = effectorPose(m, arm.effector, q, Pose::Identity());
      const Pose sf = ik.shoulderFrame(m, q, Pose::Identity());
      const VecX truth = armOf(m, ik, q);
      const double phi = ik.swivelOf(truth);
      VecX a = VecX::Zero(7);
      const IkResult r = ik.solveWithSwivel(sf, target, phi, a);
      ASSERT_TRUE(r.ok()) << i;
      EXPECT_LT((a - truth).cwiseAbs().maxCoeff(), 1e-8) << i;
      EXPECT_NEAR(ik.swivelOf(a), phi, 1e-9);
      // And the swivel lies within the reported feasible intervals.
      bool inside = false;
      for (const SwivelInterval& iv : ik.swivelIntervals(sf, target)) {
        const double t = iv.lo + std::fmod(std::fmod(phi - iv.lo, 2 * kPi) + 2 * kPi, 2 * kPi);
        inside = inside || t <= iv.hi + 1e-9;
      }
      EXPECT_TRUE(inside) << i;
    }
  }
}

TEST(HumanArmIK, FeasibleIntervalsMatchABruteForceScan) {
  const Character& c = mannequin();
  const Model& m = c.model;
  const HumanArmIK ik(m, c.arms[1]);
  Rng rng(51);
  for (int i = 0; i < 200; ++i) {
    VecX q = randomBody(m, rng);
    const Pose target = effectorPose(m, c.arms[1].effector, q, Pose::Identity());
    const Pose sf = ik.shoulderFrame(m, q, Pose::Identity());
    const auto ivs = ik.swivelIntervals(sf, target);
    ASSERT_FALSE(ivs.empty());
    for (int k = 0; k < 720; ++k) {
      const double phi = -kPi + k * kPi / 360 + 1e-4;
      double margin = 1e300;
      bool inside = false;
      for (const SwivelInterval& iv : ivs) {
        const double t = iv.lo + std::fmod(std::fmod(phi - iv.lo, 2 * kPi) + 2 * kPi, 2 * kPi);
        if (t <= iv.hi) inside = true;
        margin = std::min({margin, std::abs(t - iv.hi), std::abs(t - iv.lo), std::abs(iv.lo + 2 * kPi - t)});
      }
      if (margin < 1e-6) continue;
      VecX a = VecX::Zero(7);
      EXPECT_EQ(ik.solveWithSwivel(sf, target, phi, a).ok(), inside) << "target " << i << " phi " << phi;
    }
  }
}

// Circular distance from phi to the nearest feasible swivel (0 inside).
double distanceToIntervals(const std::vector<SwivelInterval>& ivs, double phi) {
  double best = 1e300;
  for (const SwivelInterval& iv : ivs) {
    const double t = iv.lo + std::fmod(std::fmod(phi - iv.lo, 2 * kPi) + 2 * kPi, 2 * kPi);
    best = std::min(best, t <= iv.hi ? 0.0 : std::min(t - iv.hi, iv.lo + 2 * kPi - t));
  }
  return best;
}

TEST(HumanArmIK, ContinuousWhileCarryingABox) {
  // Both hands on the sides of a box held in front of the chest (palms pressing inwards), the box swaying and
  // turning while the mannequin walks: every frame solved from the previous one, with no jump.
  const Character& c = mannequin();
  const Model& m = c.model;
  constexpr int kFrames = 2000;
  constexpr double kHalfWidth = 0.2;  // m
  for (const Arm& arm : c.arms) {
    const HumanArmIK ik(m, arm);
    const double side = arm.name == "left" ? 1 : -1;
    Mat3 grip;  // x along the fingers (forward), z out of the back of the hand (outwards)
    grip.col(0) = Vec3::UnitX();
    grip.col(2) = Vec3(0, side, 0);
    grip.col(1) = grip.col(2).cross(grip.col(0));
    VecX q = c.rest;
    std::optional<double> swivel;
    VecX prev;
    double maxStep = 0, maxSwivelStep = 0;
    for (int f = 0; f <= kFrames; ++f) {
      const double t = 10.0 * f / kFrames;  // seconds
      const Pose base = makePose(Vec3(1.2 * t, 0, 0), 0, 0, 0.1 * std::sin(0.5 * t));
      // (Pitching the box much more needs more than the 30° of ulnar deviation the wrist allows.)
      const Pose box = base * makePose(Vec3(0.4 + 0.06 * std::sin(1.3 * t), 0.03 * std::sin(0.7 * t),
                                            1.12 + 0.06 * std::sin(0.9 * t)),
                                       0.15 * std::sin(0.6 * t), 0.08 * std::sin(0.8 * t), 0.2 * std::sin(0.4 * t));
      Pose target = Pose::Identity();
      target.linear() = grip;
      target.translation() = Vec3(0, side * kHalfWidth, 0);
      target = box * target;
      IkOptions opt;
      opt.previousSwivel = swivel;
      const IkResult r = ik.solve(m, q, base, target, opt);
      ASSERT_TRUE(r.ok()) << arm.name << " frame " << f << " status " << r.status;
      const VecX a = armOf(m, ik, q);
      if (f > 0) {
        maxStep = std::max(maxStep, (a - prev).cwiseAbs().maxCoeff());
        maxSwivelStep = std::max(maxSwivelStep, std::abs(wrapAngle(r.swivel - *swivel)));
      }
      prev = a;
      swivel = r.swivel;
    }
    std::cout << "[ human arm " << arm.name << " carrying ] max joint step " << maxStep << " rad, max swivel step "
              << maxSwivelStep << " rad over " << kFrames << " frames\n";
    EXPECT_LT(maxStep, 0.05) << arm.name;
    EXPECT_LT(maxSwivelStep, 0.05) << arm.name;
  }
}

TEST(HumanArmIK, ContinuousAlongRandomSmoothMotions) {
  // Targets from smooth whole-body motions between random configurations: reachable by construction, but the
  // feasible swivel set may split and an interval the arm is on may vanish, which forces a jump (a per-frame
  // solver can't look ahead). Everywhere else the arm moves in small steps.
  const Character& c = mannequin();
  const Model& m = c.model;
  constexpr int kFrames = 400;
  for (const Arm& arm : c.arms) {
    const HumanArmIK ik(m, arm);
    Rng rng(61);
    double maxStep = 0, maxSwivelStep = 0;
    int frames = 0, forced = 0;
    for (int trial = 0; trial < 50; ++trial) {
      const VecX qa = randomBody(m, rng), qb = randomBody(m, rng);
      VecX q = qa;
      std::optional<double> swivel;
      VecX prev;
      for (int f = 0; f <= kFrames; ++f, ++frames) {
        const double s = 0.5 - 0.5 * std::cos(kPi * f / kFrames);  // eased
        const VecX qt = m.interpolate(qa, qb, s);
        const Pose target = effectorPose(m, arm.effector, qt, Pose::Identity());
        VecX body = qt;
        armSegments(m, ik, body, armOf(m, ik, q));
        IkOptions opt;
        opt.previousSwivel = swivel;
        const IkResult r = ik.solve(m, body, Pose::Identity(), target, opt);
        ASSERT_TRUE(r.ok()) << arm.name << " trial " << trial << " frame " << f;
        const VecX a = armOf(m, ik, body);
        if (f > 0) {
          const double gap = distanceToIntervals(ik.swivelIntervals(ik.shoulderFrame(m, qt, Pose::Identity()), target), *swivel);
          const double step = (a - prev).cwiseAbs().maxCoeff();
          if (gap > 0.02 && step > 0.2) {
            ++forced;  // the arm had to leave a vanishing interval
          } else {
            maxStep = std::max(maxStep, step);
            maxSwivelStep = std::max(maxSwivelStep, std::abs(wrapAngle(r.swivel - *swivel)));
          }
        }
        prev = a;
        swivel = r.swivel;
        q = body;
      }
    }
    std::cout << "[ human arm " << arm.name << " random motions ] " << frames << " frames, " << forced
              << " forced jumps (> 0.2 rad); elsewhere max joint step " << maxStep << " rad, max swivel step " << maxSwivelStep
              << " rad\n";
    // 0.15 rad a frame: smooth at 25 fps; the wider ulnar deviation (40°) lets the left arm reach a little
    // further along a swivel interval before it must move on.
    EXPECT_LT(maxStep, 0.15) << arm.name;
    EXPECT_LT(forced, frames / 1000) << arm.name;
  }
}

TEST(HumanArmIK, InlineWrapIsCoresWrapBitForBit) {
  // The solvers' fmod-free wrap (ik_math.hpp) must give core's wrapAngle and std::fmod to the last bit, the
  // sign of zero included, or the IK's answers would change.
  auto bits = [](double x) {
    std::uint64_t u;
    std::memcpy(&u, &x, sizeof u);
    return u;
  };
  std::vector<double> xs = {0.0, -0.0, kPi, -kPi, 2 * kPi, -2 * kPi, 3 * kPi, -3 * kPi, 4 * kPi, -4 * kPi, 1e300,
                            -1e300, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()};
  for (int k = -8; k <= 8; ++k)
    for (double d : {-1.0, 1.0}) xs.push_back(std::nextafter(k * kPi, d * 1e9));
  Rng rng(61);
  for (int i = 0; i < 200000; ++i) xs.push_back(rng.uniform(-5 * kPi, 5 * kPi));
  for (double x : xs) {
    if (std::isnan(x)) {
      EXPECT_TRUE(std::isnan(ikmath::fmod2Pi(x)) && std::isnan(ikmath::wrap(x)));
      continue;
    }
    ASSERT_EQ(bits(ikmath::fmod2Pi(x)), bits(std::fmod(x, 2 * kPi))) << x;
    if (std::isfinite(x)) {
      ASSERT_EQ(bits(ikmath::wrap(x)), bits(wrapAngle(x))) << x;
    }
  }
}

TEST(HumanArmIK, InlineComposeIsEigensProductBitForBit) {
  // ikmath::compose stands for Eigen's Pose * Pose in the IK (and its shoulder frame for core's FK): same bits.
  Rng rng(62);
  for (int i = 0; i < 100000; ++i) {
    Pose a = Pose::Identity(), b = Pose::Identity();
    a.linear() = rng.uniformRotation().toRotationMatrix();
    b.linear() = rng.uniformRotation().toRotationMatrix();
    a.translation() = Vec3(rng.normal(), rng.normal(), rng.normal());
    b.translation() = Vec3(rng.normal(), rng.normal(), rng.normal());
    const Pose got = ikmath::compose(a, b), want = a * b;
    ASSERT_EQ(std::memcmp(got.matrix().data(), want.matrix().data(), 16 * sizeof(double)), 0) << i;
  }
}

TEST(HumanArmIK, RefusesAChainThatIsNotAHumanArm) {
  const Character robot = loadCharacter(std::string(PORTER_DATA_DIR) + "/characters/mobile_manipulator.json");
  EXPECT_THROW(HumanArmIK(robot.model, robot.arms[0]), Error);
  Arm bad = mannequin().arms[0];
  std::swap(bad.joints[0], bad.joints[2]);
  EXPECT_THROW(HumanArmIK(mannequin().model, bad), Error);
}
