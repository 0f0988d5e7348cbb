// TUNING (§5.3) on scenes built in code, where tuning is needed: a mannequin carrying a tray walks under a low
// beam (its head hits it: the spine and head bend), past a post at elbow height (the arm chain swivels its elbow
// away), with a lug of the tray under its forearm (the same), and through a wall at knee height (locomotion: tuning
// must fail and say where).
#include <gtest/gtest.h>

#include <cmath>

#include "animation/ik/human_arm_ik.hpp"
#include "animation/residual_collisions.hpp"
#include "animation/tuning.hpp"
#include "animation/tuning/warp.hpp"
#include "core/character.hpp"
#include "core/kinematics.hpp"

using namespace porter;
using namespace porter::animation;

namespace {

constexpr double kFps = 25;
constexpr double kStep = 0.03;  // metres a frame: 0.75 m/s
const Vec3 kObjectFromBase(0.42, 0, 1.22);  // the tray in front of the chest, as in the office scene

// The office scene's pizza boxes and grasps, a floor, and the obstacles given.
Scene carryScene(const std::vector<EnvironmentItem>& obstacles) {
  Scene s;
  s.name = "tuning";
  EnvironmentItem floor;
  floor.name = "floor";
  floor.shapes.push_back(Primitive::box(Vec3(4, 4, 0.05), makePose(Vec3(1, 0, -0.06))));
  s.environment.push_back(floor);
  for (const EnvironmentItem& o : obstacles) s.environment.push_back(o);
  s.object.name = "tray";
  s.object.shapes.push_back(Primitive::box(Vec3(0.21, 0.18, 0.09)));
  s.object.grasps.push_back({"walker", "left", makePose(Vec3(-0.1, 0.24, -0.02), -kPi / 2, 0, 0)});
  s.object.grasps.push_back({"walker", "right", makePose(Vec3(-0.1, -0.24, -0.02), kPi / 2, 0, 0)});
  s.characters.push_back({"walker", "mannequin", 1.75, nullptr, ""});
  s.start.bases.push_back(Vec3::Zero());
  s.goal.bases.push_back(Vec3::Zero());
  s.start.object.position = s.goal.object.position = kObjectFromBase;
  loadSceneAssets(s);
  return s;
}

EnvironmentItem boxItem(const std::string& name, const Vec3& half, const Vec3& centre) {
  EnvironmentItem it;
  it.name = name;
  it.shapes.push_back(Primitive::box(half, makePose(centre)));
  return it;
}

// The walker goes straight along +x at kStep a frame, the spine upright, both hands closed on the tray by the
// analytic arm IK frame after frame (the same closure GENERATEANIMATION makes).
Animation carryAlongX(const Scene& s, int n) {
  const Character& ch = *s.characters[0].character;
  Animation a;
  a.fps = kFps;
  a.characters.resize(1);
  std::vector<HumanArmIK> iks;
  for (const Grasp& g : s.object.grasps) iks.emplace_back(ch.model, *findArm(ch, g.arm));
  std::vector<std::optional<double>> swivel(iks.size());
  VecX q = ch.rest;
  for (int k = 0; k < n; ++k) {
    q[0] = kStep * k;
    const Pose object = makePose(Vec3(q[0], 0, 0) + kObjectFromBase);
    for (std::size_t i = 0; i < iks.size(); ++i) {
      IkOptions opt;
      opt.previousSwivel = swivel[i];
      const IkResult r = iks[i].solve(ch.model, q, Pose::Identity(), object * s.object.grasps[i].frame, opt);
      EXPECT_TRUE(r.ok()) << "frame " << k;
      swivel[i] = r.swivel;
    }
    a.characters[0].push_back(q);
    a.object.push_back(object);
    a.times.push_back(k / kFps);
    a.segment.push_back(0);
  }
  return a;
}

double closureError(const Scene& s, const Animation& a, int k) {
  double e = 0;
  for (const Grasp& g : s.object.grasps) {
    const int c = characterIndex(s, g.character);
    const Model& m = s.characters[c].character->model;
    Data d(m);
    forwardKinematics(m, d, a.characters[c][k]);
    const Pose hand = framePose(m, d, findArm(*s.characters[c].character, g.arm)->effector);
    e = std::max(e, (hand.translation() - (a.object[k] * g.frame).translation()).norm());
  }
  return e;
}

// Largest joint-speed excess (rad/s) of the given coordinates over the original motion's, frame to frame: tuning
// adds at most maxJointSpeed to what the joint was doing.
double speedExcess(const Animation& tuned, const Animation& original, const std::vector<int>& coords) {
  double worst = -1e9;
  for (int k = 0; k + 1 < tuned.numFrames(); ++k)
    for (int i : coords) {
      const double v = std::abs(tuned.characters[0][k + 1][i] - tuned.characters[0][k][i]) * tuned.fps;
      const double v0 = std::abs(original.characters[0][k + 1][i] - original.characters[0][k][i]) * tuned.fps;
      worst = std::max(worst, v - v0);
    }
  return worst;
}

std::vector<int> coordsOf(const Model& m, DofGroup g) {
  std::vector<int> r;
  for (int j : m.jointsInGroup(g))
    for (int i = 0; i < m.joint(j).nq; ++i) r.push_back(m.joint(j).idxQ + i);
  return r;
}

struct Tuned {
  Scene scene;
  Animation original, tuned;
  ResidualReport before, after;
  TuningReport report;
};

Tuned tune(std::vector<EnvironmentItem> obstacles, std::uint64_t seed, int frames = 60) {
  Tuned t;
  t.scene = carryScene(obstacles);
  t.original = carryAlongX(t.scene, frames);
  t.tuned = t.original;
  BodyWorld world(t.scene);
  t.before = findResidualCollisions(world, t.tuned);
  t.report = tuneAnimation(world, t.tuned, t.before, seed);
  t.after = findResidualCollisions(world, t.tuned);
  return t;
}

EnvironmentItem lowBeam() { return boxItem("beam", Vec3(0.05, 1.0, 0.05), Vec3(1.0, 0, 1.76)); }
// A short post beside the path at elbow height, on the right: the elbow hits it, the hand and the tray pass.
EnvironmentItem elbowPost() { return boxItem("post", Vec3(0.025, 0.05, 0.07), Vec3(1.0, -0.315, 1.07)); }

}  // namespace

TEST(Tuning, HeadUnderALowBeamBendsSpineAndHead) {
  const Tuned t = tune({lowBeam()}, 7);
  const Model& m = t.scene.characters[0].character->model;
  // The scene needs tuning: the head, and only the adaptability chain, hits the beam.
  ASSERT_FALSE(t.before.blocks.empty());
  for (const CollisionBlock& b : t.before.blocks) EXPECT_EQ(b.chain, Chain::Adaptability);
  ASSERT_TRUE(t.report.success) << t.report.reason;
  EXPECT_TRUE(t.after.collisions.empty());
  EXPECT_GT(t.report.tunedFrames, 0);
  EXPECT_EQ(t.report.blocksTuned, 1);
  ASSERT_EQ(t.report.blocks.size(), 1u);
  const TunedBlock& b = t.report.blocks[0];
  // The tuned frames are the block and its ramps, a few frames either side; every other frame is untouched.
  EXPECT_LE(b.firstChanged, b.block.first);
  EXPECT_GE(b.lastChanged, b.block.last);
  EXPECT_GE(b.firstChanged, b.block.first - 20);
  EXPECT_LE(b.lastChanged, b.block.last + 20);
  for (int k = 0; k < t.tuned.numFrames(); ++k) {
    if (k >= b.firstChanged && k <= b.lastChanged) continue;
    EXPECT_EQ(t.tuned.characters[0][k], t.original.characters[0][k]) << "frame " << k;
  }
  // Only the spine and head moved on their own; the locomotion DOFs are as planned; the arms were re-closed.
  const std::vector<int> adapt = coordsOf(m, DofGroup::Adaptability);
  for (int k = 0; k < t.tuned.numFrames(); ++k) {
    for (int i : coordsOf(m, DofGroup::Locomotion)) EXPECT_EQ(t.tuned.characters[0][k][i], t.original.characters[0][k][i]);
    EXPECT_TRUE(m.withinLimits(t.tuned.characters[0][k])) << "frame " << k;
    EXPECT_LE(closureError(t.scene, t.tuned, k), 1e-3) << "frame " << k;
    EXPECT_EQ(t.tuned.object[k].translation(), t.original.object[k].translation());
  }
  // It leaves and regains its posture smoothly: bounded joint speed, on the spine and on the re-closed arms.
  EXPECT_LE(speedExcess(t.tuned, t.original, adapt), TuningOptions{}.maxJointSpeed + 1e-9);
  double bent = 0;
  for (int i : adapt) bent = std::max(bent, std::abs(t.tuned.characters[0][b.block.first][i] - t.original.characters[0][b.block.first][i]));
  EXPECT_GT(bent, 0.01);
}

TEST(Tuning, ElbowAgainstAPostSwivelsAway) {
  const Tuned t = tune({elbowPost()}, 3);
  const Model& m = t.scene.characters[0].character->model;
  ASSERT_FALSE(t.before.blocks.empty());
  bool grasp = false;
  for (const CollisionBlock& b : t.before.blocks) {
    EXPECT_NE(b.chain, Chain::Locomotion);
    grasp |= b.chain == Chain::Grasp;
  }
  ASSERT_TRUE(grasp);
  ASSERT_TRUE(t.report.success) << t.report.reason;
  EXPECT_TRUE(t.after.collisions.empty());
  // The loops stay closed on every frame, the spine and legs are as they were, the object on its trajectory at
  // both ends (it may only move inside a block).
  for (int k = 0; k < t.tuned.numFrames(); ++k) {
    EXPECT_LE(closureError(t.scene, t.tuned, k), 1e-3) << "frame " << k;
    EXPECT_TRUE(m.withinLimits(t.tuned.characters[0][k])) << "frame " << k;
    for (int i : coordsOf(m, DofGroup::Adaptability)) EXPECT_EQ(t.tuned.characters[0][k][i], t.original.characters[0][k][i]);
  }
  EXPECT_TRUE(t.tuned.object.front().isApprox(t.original.object.front()));
  EXPECT_TRUE(t.tuned.object.back().isApprox(t.original.object.back()));
  // Frames away from the post are untouched; the changed ones are the block and its ramps.
  ASSERT_FALSE(t.report.blocks.empty());
  for (int k = 0; k < t.tuned.numFrames(); ++k) {
    bool inside = false;
    for (const TunedBlock& b : t.report.blocks) inside |= k >= b.firstChanged && k <= b.lastChanged;
    if (!inside) {
      EXPECT_EQ(t.tuned.characters[0][k], t.original.characters[0][k]) << "frame " << k;
    }
  }
  // The arm leaves and regains its posture without a jump. The swivel moves at most maxJointSpeed; the joint
  // angles follow it through the IK, so their speed bound is looser (about twice).
  EXPECT_LE(speedExcess(t.tuned, t.original, coordsOf(m, DofGroup::Grasp)), 2.5 * TuningOptions{}.maxJointSpeed);
}

TEST(Tuning, ForearmInTheCarriedObjectSwivelsOut) {
  // A lug on the tray, under the right forearm near the elbow as the plain carry holds it (1 cm into the capsule):
  // a collision of the forearm with the object it carries, which the right hand holds. Detected on the grasp chain
  // and tuned like any other: the elbow swivels off it.
  const Scene plain = carryScene({});
  const Animation carry = carryAlongX(plain, 1);
  const Model& m = plain.characters[0].character->model;
  Data d(m);
  forwardKinematics(m, d, carry.characters[0][0]);
  const int forearm = m.bodyIndex("r_forearm");
  const Vec3 onAxis = d.bodyPoses[forearm] * Vec3(0.08, 0, 0);
  const double lug = 0.015;
  const Vec3 at = carry.object[0].inverse() * (onAxis - Vec3(0, 0, 0.04 + lug - 0.01));

  Tuned t;
  t.scene = carryScene({});
  t.scene.object.shapes.push_back(Primitive::box(Vec3::Constant(lug), makePose(at)));
  loadSceneAssets(t.scene);
  t.original = carryAlongX(t.scene, 40);
  t.tuned = t.original;
  BodyWorld world(t.scene);
  t.before = findResidualCollisions(world, t.tuned);
  ASSERT_EQ(t.before.collidingFrames, 40) << "the lug rides with the tray: every frame";
  for (const CollisionBlock& b : t.before.blocks) EXPECT_EQ(b.chain, Chain::Grasp);
  world.placeFrame(t.tuned, 0);
  EXPECT_TRUE(world.world().collides(world.group(0, forearm), world.objectGroup()));
  t.report = tuneAnimation(world, t.tuned, t.before, 7);
  t.after = findResidualCollisions(world, t.tuned);
  ASSERT_TRUE(t.report.success) << t.report.reason;
  EXPECT_TRUE(t.after.collisions.empty());
  for (int k = 0; k < t.tuned.numFrames(); ++k) {
    EXPECT_LE(closureError(t.scene, t.tuned, k), 1e-3) << "frame " << k;
    world.placeFrame(t.tuned, k);
    EXPECT_FALSE(world.world().collides(world.group(0, forearm), world.objectGroup())) << "frame " << k;
  }
}

TEST(Tuning, LegsThroughAWallFailWithTheFrame) {
  const Tuned t = tune({boxItem("wall", Vec3(0.05, 1.0, 0.2), Vec3(1.0, 0, 0.3))}, 1);
  ASSERT_FALSE(t.before.blocks.empty());
  EXPECT_FALSE(t.report.success);
  EXPECT_GE(t.report.blocksFailed, 1);
  EXPECT_FALSE(t.report.reason.empty());
  bool inBlock = false;
  for (const CollisionBlock& b : t.before.blocks)
    inBlock |= b.chain == Chain::Locomotion && t.report.failedFrame >= b.first && t.report.failedFrame <= b.last;
  EXPECT_TRUE(inBlock) << "failed frame " << t.report.failedFrame;
  EXPECT_EQ(t.report.tunedFrames, 0);  // nothing is tuned when the path itself must change
  // The typed failure names the block: the walker's legs, frames around the failed one.
  const CollisionBlock& failed = t.report.failedBlock;
  EXPECT_EQ(failed.character, 0);
  EXPECT_EQ(failed.chain, Chain::Locomotion);
  EXPECT_LE(failed.first, t.report.failedFrame);
  EXPECT_GE(failed.last, t.report.failedFrame);
}

TEST(Tuning, BeamTooLowForTheSpineFails) {
  // The beam at chest height: no spine and head posture clears it, and tuning says so on a frame of the block.
  const Tuned t = tune({boxItem("beam", Vec3(0.05, 1.0, 0.05), Vec3(1.0, 0, 1.50))}, 1);
  ASSERT_FALSE(t.before.blocks.empty());
  EXPECT_FALSE(t.report.success);
  bool inBlock = false;
  for (const CollisionBlock& b : t.before.blocks)
    inBlock |= t.report.failedFrame >= b.first && t.report.failedFrame <= b.last;
  EXPECT_TRUE(inBlock) << "failed frame " << t.report.failedFrame;
  EXPECT_FALSE(t.report.reason.empty());
  EXPECT_NE(t.report.failedBlock.chain, Chain::Locomotion);
  EXPECT_LE(t.report.failedBlock.first, t.report.failedFrame);
  EXPECT_GE(t.report.failedBlock.last, t.report.failedFrame);
}

TEST(Tuning, SameSeedSameResult) {
  const Tuned a = tune({lowBeam(), elbowPost()}, 11);
  const Tuned b = tune({lowBeam(), elbowPost()}, 11);
  ASSERT_TRUE(a.report.success) << a.report.reason;
  ASSERT_EQ(a.tuned.numFrames(), b.tuned.numFrames());
  for (int k = 0; k < a.tuned.numFrames(); ++k) {
    EXPECT_EQ(a.tuned.characters[0][k], b.tuned.characters[0][k]);
    EXPECT_TRUE(a.tuned.object[k].isApprox(b.tuned.object[k], 0));
  }
  EXPECT_EQ(a.report.tunedFrames, b.report.tunedFrames);
  EXPECT_TRUE(a.after.collisions.empty());
}

TEST(Tuning, BlockAtTheStartOrEndOfTheAnimation) {
  // The walker starts (and, in the second run, ends) under the beam: the animation begins bent and regains its
  // posture, or leaves it and ends bent. Both are tuned; the frames far from the beam are untouched.
  for (bool atStart : {true, false}) {
    const double x = atStart ? 0.0 : 0.03 * 39;  // the head under the beam at the first or the last frame
    const Tuned t = tune({boxItem("beam", Vec3(0.05, 1.0, 0.05), Vec3(x + 0.01, 0, 1.76))}, 5, 40);
    ASSERT_FALSE(t.before.blocks.empty());
    const CollisionBlock& b = t.before.blocks.front();
    EXPECT_EQ(atStart ? b.first : b.last, atStart ? 0 : 39);
    ASSERT_TRUE(t.report.success) << t.report.reason;
    EXPECT_TRUE(t.after.collisions.empty());
    const int far = atStart ? 39 : 0;
    EXPECT_EQ(t.tuned.characters[0][far], t.original.characters[0][far]);
    const Model& m = t.scene.characters[0].character->model;
    EXPECT_LE(speedExcess(t.tuned, t.original, coordsOf(m, DofGroup::Adaptability)),
              TuningOptions{}.maxJointSpeed + 1e-9);
  }
}

TEST(Tuning, ArmsHangingAtTheSidesAreNotResidualCollisions) {
  // Every joint at zero: the arms hang straight, the upper arms' capsules inside the flank's. A modelling
  // artefact, like the pairs touching at rest: neither chain reports it (no swivel within the limits clears it).
  const Scene s = carryScene({});
  const Model& m = s.characters[0].character->model;
  BodyWorld world(s);
  VecX q = m.neutral();
  q.segment<3>(0) = Vec3(0, 0, s.characters[0].character->rootHeight());
  world.placeCharacter(0, q);
  world.placeObject(makePose(Vec3(3, 3, 3)));
  // (The forearms and hands then touch the hips and thighs: those pairs stay checked, so only the upper arms.)
  const std::vector<int> upper = {m.bodyIndex("l_upperarm"), m.bodyIndex("r_upperarm")};
  const std::vector<int>& legs = world.chainBodies(0, Chain::Locomotion);
  EXPECT_FALSE(world.bodiesCollide(0, upper, legs));
  // The same arms pushed into the torso's middle still count: the filter is for that pose's pairs, not the arms.
  const int shoulder = m.jointIndex("r_shoulder");
  ASSERT_GE(shoulder, 0);
  bool found = false;
  for (double a : {-1.2, -0.9, 0.9, 1.2})
    for (int axis = 0; axis < 3 && !found; ++axis) {
      VecX p = q;
      p[m.joint(shoulder).idxQ + axis] = a;
      world.placeCharacter(0, p);
      found = world.bodiesCollide(0, upper, legs);
    }
  EXPECT_TRUE(found);
}

// The warp on its own: frames 10-14 of 30 need alpha >= 0.5, every other frame is free.
TEST(Warp, GivesUpACandidateDearerThanTheBest) {
  tuning::WarpProblem p;
  p.numFrames = 30;
  p.first = 10;
  p.last = 14;
  p.feasible = [](int k, double a) { return k < 10 || k > 14 || a >= 0.5; };
  p.slope = [](int) { return 0.1; };
  p.cost = [](const std::vector<double>& alpha, int) {
    double c = 0;
    for (double a : alpha) c += a;
    return c;
  };
  const tuning::WarpResult clear = tuning::solveWarp(p);
  ASSERT_TRUE(clear.ok);
  EXPECT_FALSE(clear.dominated);
  EXPECT_GE(clear.alpha[12], 0.5);
  p.giveUpAt = p.cost(clear.alpha, 0);  // the same candidate again can't beat itself
  const tuning::WarpResult again = tuning::solveWarp(p);
  EXPECT_FALSE(again.ok);
  EXPECT_TRUE(again.dominated);
  p.giveUpAt = 2 * p.cost(clear.alpha, 0);
  EXPECT_TRUE(tuning::solveWarp(p).ok);
}

TEST(Warp, FramesThatFailedBeforeAreAskedFirst) {
  tuning::WarpProblem p;
  p.numFrames = 20;
  p.first = 2;
  p.last = 17;
  std::vector<int> asked;
  p.feasible = [&](int k, double) {
    asked.push_back(k);
    return k != 15;  // frame 15 can't be cleared
  };
  p.slope = [](int) { return 0.1; };
  tuning::WarpResult w = tuning::solveWarp(p);
  ASSERT_FALSE(w.ok);
  EXPECT_EQ(w.badFrame, 15);
  EXPECT_EQ(asked.front(), 2);
  tuning::rememberFailure(p, w);
  asked.clear();
  w = tuning::solveWarp(p);
  EXPECT_FALSE(w.ok);
  ASSERT_FALSE(asked.empty());
  EXPECT_EQ(asked.front(), 15);
  EXPECT_LT(asked.size(), 5u);
}

TEST(Warp, SearchFromTheNeighboursAnswerFindsTheSameContact) {
  tuning::WarpProblem p;
  p.numFrames = 1;
  int calls = 0;
  double contact = 0.37;
  p.feasible = [&](int, double a) {
    ++calls;
    return a >= contact;
  };
  const double plain = tuning::minFeasibleAlpha(p, 0, 0.0);
  const int plainCalls = calls;
  for (double hint : {0.3, 0.4, 0.9, 0.05}) {
    calls = 0;
    EXPECT_EQ(tuning::minFeasibleAlphaNear(p, 0, hint), plain) << hint;
    if (std::abs(hint - contact) < 0.1) {
      EXPECT_LT(calls, plainCalls) << hint;
    }
  }
  // Free only in a window below the hint: still found.
  p.feasible = [](int, double a) { return a > 0.2 && a < 0.3; };
  EXPECT_GT(tuning::minFeasibleAlphaNear(p, 0, 0.8), 0.2);
  p.feasible = [](int, double) { return false; };
  EXPECT_LT(tuning::minFeasibleAlphaNear(p, 0, 0.5), 0);
}
