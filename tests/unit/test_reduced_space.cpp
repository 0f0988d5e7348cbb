// The reduced cooperative system on a small scene built in code: a floor, a wall with a doorway, one mannequin
// holding a tray in both hands (kept horizontal), and a robot in a second variant.
#include <gtest/gtest.h>

#include "core/scene.hpp"
#include "core/scene_check.hpp"
#include "planner/guide_path.hpp"
#include "planner/path_planning.hpp"
#include "planner/planner.hpp"
#include "planner/reduced_space.hpp"

using namespace porter;
using namespace porter::planner;

namespace {

Scene trayScene(bool withRobot) {
  Scene s;
  s.name = withRobot ? "tray_robot" : "tray";
  EnvironmentItem floor;
  floor.name = "floor";
  floor.shapes.push_back(Primitive::box(Vec3(4, 3, 0.05), makePose(Vec3(0, 0, -0.06))));
  s.environment.push_back(floor);
  EnvironmentItem wall;
  wall.name = "wall";  // at x = 0, doorway 1.2 m wide around y = 0
  wall.shapes.push_back(Primitive::box(Vec3(0.1, 1.2, 1.3), makePose(Vec3(0, 1.8, 1.3))));
  wall.shapes.push_back(Primitive::box(Vec3(0.1, 1.2, 1.3), makePose(Vec3(0, -1.8, 1.3))));
  s.environment.push_back(wall);
  s.object.name = "tray";
  s.object.keepHorizontal = !withRobot;
  s.object.shapes.push_back(Primitive::box(Vec3(0.2, 0.2, 0.03)));
  // Hands on the tray's left and right edges, fingers forward, palms pressing inwards.
  const Mat3 leftR = (Mat3() << 1, 0, 0, 0, 0, 1, 0, -1, 0).finished();   // x fwd, z = +y (out of the left edge)
  const Mat3 rightR = (Mat3() << 1, 0, 0, 0, 0, -1, 0, 1, 0).finished();  // z = -y
  Pose l = Pose::Identity(), r = Pose::Identity();
  l.linear() = leftR;
  l.translation() = Vec3(0, 0.2, 0);
  r.linear() = rightR;
  r.translation() = Vec3(0, -0.2, 0);
  s.object.grasps.push_back({"walker", "left", l});
  s.object.grasps.push_back({"walker", "right", r});
  s.characters.push_back({"walker", "mannequin", 0, nullptr, ""});
  s.start.object.position = Vec3(-1.55, 0, 1.15);
  s.start.bases.push_back(Vec3(-2.0, 0, 0));
  s.goal.object.position = Vec3(2.45, 0.3, 1.15);
  s.goal.bases.push_back(Vec3(2.0, 0.3, 0));
  if (withRobot) {
    s.characters.push_back({"bot", "mobile_manipulator", 0, nullptr, ""});
    Pose g = Pose::Identity();
    g.translation() = Vec3(0.2, 0, 0.03);
    s.object.grasps.push_back({"bot", "arm", g});
    s.start.bases.push_back(Vec3(-1.0, 0, kPi));
    s.goal.bases.push_back(Vec3(3.0, 0.3, kPi));
  }
  loadSceneAssets(s);
  return s;
}

}  // namespace

TEST(ReducedSpace, DimensionsAndStartValidity) {
  const Scene s = trayScene(false);
  ReducedSpace space(s);
  EXPECT_EQ(space.dimension(), 7);
  const VecX start = toReducedVector(s, s.start);
  EXPECT_EQ(space.whyInvalid(start), "");
  EXPECT_TRUE(space.isValid(start));
  EXPECT_GT(space.collisionChecks(), 0u);
  const Scene s2 = trayScene(true);
  ReducedSpace space2(s2);
  EXPECT_EQ(space2.dimension(), 12);
}

TEST(ReducedSpace, GuidedSamplesSatisfyTheCooperativeSpace) {
  const Scene s = trayScene(false);
  ReducedSpace space(s);
  Rng rng(3);
  int inside = 0;
  for (int i = 0; i < 300; ++i) {
    const VecX q = space.sample(rng);
    inside += space.cooperative().satisfied(q);
  }
  EXPECT_GE(inside, 290);  // the sampler builds configurations inside the limits, it doesn't reject its way there
}

TEST(ReducedSpace, LocalPathBreakingTheConstraintInTheMiddleIsInvalid) {
  const Scene s = trayScene(false);
  ReducedSpace space(s);
  const ReducedSystem& sys = space.system();
  const VecX a = toReducedVector(s, s.start);
  // The whole group turned rigidly by 120 degrees about the tray: the same grip at both ends, so both are valid.
  VecX b = a;
  const double turn = 2 * kPi / 3;
  b[3] = wrapAngle(a[3] + turn);
  const Vec2 centre = a.head<2>();
  const Vec2 walker = a.segment<2>(4) - centre;
  b.segment<2>(4) = centre + Eigen::Rotation2Dd(turn) * walker;
  b[6] = wrapAngle(a[6] + turn);
  ASSERT_TRUE(space.isValid(a));
  ASSERT_TRUE(space.isValid(b));
  // In between, the tray turns on the spot while the walker walks its forward Bezier: out of reach or into it.
  const CompositePath path = sys.steer(a, b);
  int invalid = 0;
  for (int k = 1; k < 20; ++k) invalid += !space.isValid(path.eval(k / 20.0));
  EXPECT_GT(invalid, 0);
  EXPECT_FALSE(space.checkMotion(a, b));
  // A short straight step of the whole group is fine.
  VecX c = a;
  c[0] += 0.2;
  c[4] += 0.2;
  EXPECT_TRUE(space.isValid(c));
  EXPECT_TRUE(space.checkMotion(a, c));
  VecX far = a;
  far[0] += 1.0;  // tray 1 m ahead, walker stays: the end itself is out of reach
  EXPECT_FALSE(space.isValid(far));
  EXPECT_NE(space.whyInvalid(far).find("out of reach"), std::string::npos) << space.whyInvalid(far);
}

TEST(ReducedSpace, PlansThroughTheDoorway) {
  for (bool robot : {false, true}) {
    Scene s = trayScene(robot);
    s.parameters.seed = 2;
    PathPlanning plan(s, {});
    plan.learn();
    ASSERT_TRUE(plan.computePath()) << plan.reason();
    ReducedSpace& space = plan.space();
    for (const Path* p : {&plan.rawPath(), &plan.path()})
      for (std::size_t i = 0; i + 1 < p->waypoints.size(); ++i) {
        EXPECT_TRUE(space.isValid(p->waypoints[i]));
        EXPECT_TRUE(space.checkMotion(p->waypoints[i], p->waypoints[i + 1]));
      }
    // Every frame of the trajectory is valid too (collision-free reduced model, constraints held).
    const Trajectory& t = plan.sample();
    for (const VecX& q : t.frames) EXPECT_TRUE(space.isValid(q));
  }
}

TEST(ReducedSpace, GuidePathIsMadeOfValidLocalPaths) {
  const Scene s = trayScene(false);
  ReducedSpace space(s);
  const GuidePath g = findGuidePath(space);
  ASSERT_TRUE(g.found);
  for (std::size_t i = 0; i + 1 < g.configurations.size(); ++i) EXPECT_TRUE(space.isValid(g.configurations[i + 1]));
}
