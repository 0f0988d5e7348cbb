// Residual collisions (§5.3) on scenes built in code: a mannequin standing by a low bar, its head in the bar
// on some frames only; the detector labels the chain and groups contiguous frames into blocks. A forearm in the
// object it holds is a collision like any other.
#include <gtest/gtest.h>

#include "animation/residual_collisions.hpp"
#include "core/character.hpp"
#include "core/error.hpp"
#include "core/kinematics.hpp"
#include "core/scene_check.hpp"

using namespace porter;
using namespace porter::animation;

namespace {

Scene barScene() {
  Scene s;
  s.name = "bar";
  EnvironmentItem floor;
  floor.name = "floor";
  floor.shapes.push_back(Primitive::box(Vec3(3, 3, 0.05), makePose(Vec3(0, 0, -0.06))));
  EnvironmentItem bar;
  bar.name = "bar";  // a bar across the path at head height, 1 m ahead
  bar.shapes.push_back(Primitive::box(Vec3(0.05, 1.0, 0.05), makePose(Vec3(1.0, 0, 1.65))));
  s.environment = {floor, bar};
  s.object.name = "tray";
  s.object.shapes.push_back(Primitive::box(Vec3(0.15, 0.15, 0.02)));
  s.characters.push_back({"walker", "mannequin", 0, nullptr, ""});
  s.start.bases.push_back(Vec3::Zero());
  s.goal.bases.push_back(Vec3::Zero());
  s.start.object.position = s.goal.object.position = Vec3(0.5, 0, 1.0);
  loadSceneAssets(s);
  return s;
}

// The walker steps forward 0.1 m a frame: from x = 0 to 2 m; the bar at x = 1 m catches the head in between.
Animation walkUnderBar(const Scene& s, int n) {
  Animation a;
  const Character& c = *s.characters[0].character;
  a.characters.resize(1);
  for (int k = 0; k < n; ++k) {
    VecX q = c.rest;
    q[0] = 0.1 * k;
    a.characters[0].push_back(q);
    a.times.push_back(k / 25.0);
    a.object.push_back(makePose(Vec3(3, 3, 2)));  // far away: only the walker matters here
    a.segment.push_back(0);
  }
  a.fps = 25;
  return a;
}

}  // namespace

TEST(ResidualCollisions, HeadInTheBarIsAnAdaptabilityBlock) {
  const Scene s = barScene();
  BodyWorld world(s);
  const Animation a = walkUnderBar(s, 21);
  const ResidualReport r = findResidualCollisions(world, a);
  ASSERT_FALSE(r.collisions.empty());
  bool adaptability = false;
  for (const ChainCollision& c : r.collisions) {
    EXPECT_GE(c.frame, 7);  // the head (r 0.1) reaches the bar (x 0.95) only once the walker is near it
    EXPECT_LE(c.frame, 12);
    adaptability |= c.chain == Chain::Adaptability;
    EXPECT_NE(c.chain, Chain::Locomotion);  // the legs pass under the bar
  }
  EXPECT_TRUE(adaptability);
  // One block per colliding chain, contiguous.
  for (const CollisionBlock& b : r.blocks) {
    EXPECT_EQ(b.character, 0);
    EXPECT_LE(b.first, b.last);
  }
  EXPECT_GT(world.checks(), 0u);
}

TEST(ResidualCollisions, RestPoseTouchingPairsAreNotCollisions) {
  const Scene s = barScene();
  BodyWorld world(s);
  Animation a = walkUnderBar(s, 3);  // x = 0 .. 0.2: far from the bar
  EXPECT_TRUE(findResidualCollisions(world, a).collisions.empty());
}

TEST(ResidualCollisions, BlocksGroupContiguousFramesPerChain) {
  std::vector<ChainCollision> c = {{3, 0, Chain::Adaptability}, {4, 0, Chain::Adaptability},
                                   {5, 0, Chain::Adaptability}, {9, 0, Chain::Adaptability},
                                   {4, 0, Chain::Grasp},        {4, 1, Chain::Grasp}};
  const auto blocks = groupIntoBlocks(c);
  ASSERT_EQ(blocks.size(), 4u);
  int adaptBlocks = 0;
  for (const CollisionBlock& b : blocks)
    if (b.chain == Chain::Adaptability) {
      ++adaptBlocks;
      EXPECT_TRUE((b.first == 3 && b.last == 5) || (b.first == 9 && b.last == 9));
    }
  EXPECT_EQ(adaptBlocks, 2);
}

TEST(ResidualCollisions, BorrowedWorldAnswersAsTheWhole) {
  const Scene s = barScene();
  const Animation a = walkUnderBar(s, 21);
  const std::unique_ptr<CollisionWorld> planner = makeCollisionWorld(s);  // what the pipeline lends
  BodyWorld whole(s), borrowed(s, *planner);
  const ResidualReport r = findResidualCollisions(whole, a);
  ASSERT_FALSE(r.collisions.empty());
  const ResidualReport rc = findResidualCollisions(borrowed, a);
  ASSERT_EQ(r.collisions.size(), rc.collisions.size());
  for (std::size_t i = 0; i < r.collisions.size(); ++i) {
    EXPECT_EQ(r.collisions[i].frame, rc.collisions[i].frame);
    EXPECT_EQ(r.collisions[i].chain, rc.collisions[i].chain);
  }
}

TEST(ResidualCollisions, RememberedFramePlacementsAnswerAsFreshOnes) {
  // Tuning comes back to frames again and again and writes some of them: every answer must be the one a world
  // that never saw the frame before gives.
  const Scene s = barScene();
  Animation a = walkUnderBar(s, 21);
  const Model& m = s.characters[0].character->model;
  int bend = -1;  // a spine or neck coordinate: bending it moves the head in or out of the bar
  for (int j = 1; j < m.numJoints() && bend < 0; ++j)
    if (m.joint(j).group == Chain::Adaptability && m.joint(j).nq > 0) bend = m.joint(j).idxQ;
  ASSERT_GE(bend, 0);
  BodyWorld world(s);
  Rng rng(3);
  int differ = 0;
  for (int visit = 0; visit < 120; ++visit) {
    const int k = rng.uniformInt(0, a.numFrames() - 1);
    if (visit % 3 == 2) a.characters[0][k][bend] = rng.uniform(-0.8, 0.8);  // the frame is written
    VecX q = a.characters[0][k];
    if (visit % 2) q[bend] += 0.3;  // a blend of that frame
    world.placeObject(a.object[k]);
    if (visit % 2) world.placeCharacter(0, q, a, k);
    else world.placeFrame(a, k);
    BodyWorld fresh(s);
    fresh.placeObject(a.object[k]);
    fresh.placeCharacter(0, q);
    for (Chain chain : {Chain::Locomotion, Chain::Grasp, Chain::Adaptability})
      ASSERT_EQ(world.chainCollides(0, chain), fresh.chainCollides(0, chain)) << "visit " << visit << " frame " << k;
    differ += world.chainCollides(0, Chain::Adaptability);
  }
  EXPECT_GT(differ, 5);  // the head met the bar on some visits and not on others
  EXPECT_LT(differ, 115);
}

namespace {

// A mannequin with its right arm straight out in front, a plate flat on its right palm holding the grasp frame,
// reaching `behind` metres back from the grip along the hand (the wrist is 7.5 cm back); no environment.
struct HeldPlate {
  Scene scene;
  Animation anim;
};

HeldPlate plateOnThePalm(double behind) {
  HeldPlate h;
  Scene& s = h.scene;
  s.name = "held plate";
  s.characters.push_back({"walker", "mannequin", 0, nullptr, ""});
  s.start.bases.push_back(Vec3::Zero());
  s.goal.bases.push_back(Vec3::Zero());
  const double front = 0.1, half = (front + behind) / 2, thick = 0.02;
  s.object.name = "plate";
  s.object.shapes.push_back(Primitive::box(Vec3(half, 0.05, thick)));
  s.object.grasps.push_back({"walker", "right", makePose(Vec3(half - front, 0, thick))});  // on its top face
  loadSceneAssets(s);
  const Character& ch = *s.characters[0].character;
  const Model& m = ch.model;
  VecX q = ch.rest;
  q.segment<3>(m.joint(m.jointIndex("r_shoulder")).idxQ) = Vec3(0, 0, kPi / 2);  // flexed forward
  q[m.joint(m.jointIndex("r_elbow")).idxQ] = 0;
  Data d(m);
  forwardKinematics(m, d, q);
  const Pose object = framePose(m, d, findArm(ch, "right")->effector) * s.object.grasps[0].frame.inverse();
  h.anim.characters.resize(1);
  for (int k = 0; k < 4; ++k) {
    h.anim.characters[0].push_back(q);
    h.anim.object.push_back(object);
    h.anim.times.push_back(k / 25.0);
    h.anim.segment.push_back(0);
  }
  return h;
}

}  // namespace

TEST(ResidualCollisions, AForearmInTheHeldObjectIsAGraspCollision) {
  // The plate ends 2.5 cm behind the wrist: the hand lies on it by design, and nothing else touches it.
  {
    const HeldPlate h = plateOnThePalm(0.1);
    BodyWorld world(h.scene);
    EXPECT_TRUE(findResidualCollisions(world, h.anim).collisions.empty());
  }
  // Reaching back under the forearm, it meets the forearm's capsule on every frame: the grasp chain's, one block,
  // though the grasp names the hand.
  const HeldPlate h = plateOnThePalm(0.25);
  BodyWorld world(h.scene);
  const ResidualReport r = findResidualCollisions(world, h.anim);
  EXPECT_EQ(r.collidingFrames, 4);
  ASSERT_EQ(r.blocks.size(), 1u);
  EXPECT_EQ(r.blocks[0].chain, Chain::Grasp);
  EXPECT_EQ(r.blocks[0].first, 0);
  EXPECT_EQ(r.blocks[0].last, 3);
  const Model& m = h.scene.characters[0].character->model;
  world.placeFrame(h.anim, 0);
  EXPECT_TRUE(world.world().collides(world.group(0, m.bodyIndex("r_forearm")), world.objectGroup()));
  EXPECT_FALSE(world.world().pairIgnored(world.group(0, m.bodyIndex("r_forearm")), world.objectGroup()));
  EXPECT_TRUE(world.world().pairIgnored(world.group(0, m.bodyIndex("r_hand")), world.objectGroup()))
      << "the holding hand alone is left out against its object";
  EXPECT_FALSE(world.world().pairIgnored(world.group(0, m.bodyIndex("l_hand")), world.objectGroup()));
}

TEST(ResidualCollisions, AHoldingHandDeepInTheObjectIsRefused) {
  // The body holding a grasp frame is left out against the object only while its grasp keeps it within 2 mm.
  HeldPlate h = plateOnThePalm(0.1);
  Scene& s = h.scene;
  s.object.grasps[0].frame.translation().z() -= 0.0015;
  EXPECT_NO_THROW(BodyWorld{s});
  s.object.grasps[0].frame.translation().z() -= 0.0025;  // 4 mm in
  try {
    BodyWorld world(s);
    ADD_FAILURE() << "a hand 4 mm into its object was accepted";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("/object/grasps/0"), std::string::npos) << what;
    EXPECT_NE(what.find("walker/right"), std::string::npos) << what;
    EXPECT_NE(what.find("r_hand"), std::string::npos) << what;
    EXPECT_NE(what.find("4.0 mm"), std::string::npos) << what;
  }
}
