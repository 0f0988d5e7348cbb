// GENERATEANIMATION closes every grasp on every frame (§5.2; closure at most 1 mm, no IK failure) when stage I
// keeps only configurations whose grasps the arms' IK reaches (animation/grasp_feasibility.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "animation/generate_animation.hpp"
#include "animation/grasp_feasibility.hpp"
#include "animation/locomotion/locomotion_controllers.hpp"
#include "animation/pipeline.hpp"
#include "core/error.hpp"
#include "core/kinematics.hpp"
#include "core/scene_json.hpp"
#include "planner/path_planning.hpp"

using namespace porter;
using namespace porter::animation;
using namespace porter::planner;

namespace {

Scene scene(const std::string& name) { return loadScene(std::string(PORTER_DATA_DIR) + "/scenes/" + name + ".json"); }

const std::vector<Clip>& library() {
  static const std::vector<Clip> lib = loadLibrary();
  return lib;
}

void closesEveryFrame(const std::string& name, std::uint64_t seed, bool checkRobots = false) {
  const Scene s = scene(name);
  PathPlanningOptions o;
  o.seed = seed;
  GraspFeasibilityOptions fo;
  fo.checkRobots = checkRobots;
  o.configurationFilter = makeGraspFeasibilityFilter(s, library(), fo);
  PathPlanning plan(s, o);
  plan.learn();
  ASSERT_TRUE(plan.computePath()) << name << ": " << plan.reason();
  EXPECT_GT(plan.space().filterChecks(), 0u);
  const Trajectory& t = plan.sample();
  GenerateReport rep;
  const Animation anim = generateAnimation(plan.space().system(), t, library(), rep);
  ASSERT_EQ(anim.object.size(), t.frames.size());
  EXPECT_EQ(rep.ikFailures, 0) << name;
  EXPECT_LE(rep.closureErrorMax, 1e-3) << name;
  EXPECT_LE(rep.closureAngleMax, 1e-3) << name;
  std::cout << "[ " << name << " seed " << seed << " ] frames " << t.frames.size() << ", closure "
            << rep.closureErrorMax << " m, filter refused " << plan.space().filterRejections() << " of "
            << plan.space().filterChecks() << ", foot sliding " << rep.footSlidingPerStep << " m/step\n";
}

// Frames where a mannequin's forearm is inside its own pelvis, spine or head, in stage II's animation.
int forearmsInTrunk(const std::string& name, std::uint64_t seed) {
  const Scene s = scene(name);
  PipelineOptions o;
  o.planning.seed = seed;
  Pipeline pipeline(s, o);
  pipeline.learn();
  EXPECT_TRUE(pipeline.plan()) << pipeline.reason();
  EXPECT_TRUE(pipeline.animate()) << pipeline.reason();
  const Animation& anim = pipeline.untunedAnimation();
  BodyWorld world(s, pipeline.planning().space().world());
  int frames = 0;
  for (int k = 0; k < anim.numFrames(); ++k) {
    world.placeFrame(anim, k);
    bool hit = false;
    for (int c = 0; c < world.numCharacters() && !hit; ++c) {
      const Model& m = s.characters[c].character->model;
      for (int f = 0; f < m.numBodies() && !hit; ++f) {
        if (m.body(f).name.find("forearm") == std::string::npos) continue;
        for (int b = 0; b < m.numBodies() && !hit; ++b)
          if (b == 0 || m.joint(b).group == DofGroup::Adaptability)
            hit = world.world().collides(world.group(c, f), world.group(c, b));
      }
    }
    frames += hit;
  }
  return frames;
}

}  // namespace

// The arms carry as the mannequin stands at rest, the elbows by the flanks: a slab held at the waist by two
// carriers leaves every forearm outside the belly (with comfort at the joints' zero, some 220 frames of 709 had
// one through it, for TUNING to swivel out).
TEST(GenerateAnimation, CarryingForearmsStayOutOfTheTrunk) {
  EXPECT_EQ(forearmsInTrunk("columns", 1), 0);
  EXPECT_EQ(forearmsInTrunk("workout", 2), 0);
}

TEST(GraspClosure, Office) { closesEveryFrame("office", 1); }
TEST(GraspClosure, Workout) { closesEveryFrame("workout", 2); }
TEST(GraspClosure, Columns) { closesEveryFrame("columns", 1); }
TEST(GraspClosure, LivingRoom) { closesEveryFrame("living_room", 1); }
TEST(GraspClosure, WorkoutCheckingTheRobotToo) { closesEveryFrame("workout", 3, true); }

TEST(GraspFeasibility, StartAndGoalOfEveryScenePass) {
  // Planning starts from the user's configurations: the test must accept them, margin included.
  for (const char* name : {"office", "workout", "columns", "living_room", "factory"}) {
    const Scene s = scene(name);
    const GraspFeasibility f(s, library());
    EXPECT_EQ(f.failures(toReducedVector(s, s.start)), 0) << name << " start";
    EXPECT_EQ(f.failures(toReducedVector(s, s.goal)), 0) << name << " goal";
  }
}

TEST(GraspFeasibility, FewPosturesStandForTheWholeGait) {
  // Configurations the default test accepts (a few spanning postures, limits narrowed) close from every
  // posture of every clip at 16 phases with the real limits; and the margin refuses few that would close.
  for (const char* name : {"office", "living_room"}) {
    const Scene s = scene(name);
    // The arms only: the trunk and forearm tests use the postures' union, which grows with more postures.
    GraspFeasibilityOptions arms;
    arms.checkTrunk = arms.checkForearms = false;
    const GraspFeasibility f(s, library(), arms);
    GraspFeasibilityOptions every = arms;
    every.limitMargin = 0;
    every.postureTolerance = 0;
    every.phases = 16;
    const GraspFeasibility full(s, library(), every);
    EXPECT_LT(f.postures(0), full.postures(0));
    ReducedSpace space(s);
    Rng rng(7);
    int accepted = 0, closes = 0, unsound = 0;
    for (int i = 0; i < 2000; ++i) {
      const VecX q = space.sample(rng);
      if (!space.cooperative().satisfied(q)) continue;
      const bool a = f(q), b = full(q);
      EXPECT_EQ(a, f.failures(q) == 0);
      accepted += a;
      closes += b;
      unsound += a && !b;
    }
    EXPECT_EQ(unsound, 0) << name;
    EXPECT_GT(closes, 100) << name;
    EXPECT_GT(accepted, 0.8 * closes) << name;
    std::cout << "[ " << name << " ] postures " << f.postures(0) << " of " << full.postures(0) << ", accepted "
              << accepted << ", close from every posture " << closes << "\n";
  }
}

TEST(GraspFeasibility, AnswersByPlacementRelativeToEachCharacter) {
  // The arms and trunk don't know where in the world the group stands: a rigid move of the whole group (the
  // lattice guide's steps) gets the answer of the placement already asked, from memory.
  const Scene s = scene("columns");
  GraspFeasibilityOptions noEnvironment;
  noEnvironment.checkForearms = false;  // the forearms meet the environment, which does depend on where
  const GraspFeasibility f(s, library(), noEnvironment), fresh(s, library(), noEnvironment);
  ReducedSpace space(s);
  const ReducedSystem& sys = space.system();
  Rng rng(11);
  int accepted = 0, asked = 0;
  for (int i = 0; i < 300; ++i) {
    const VecX q = space.sample(rng);
    if (!space.cooperative().satisfied(q)) continue;
    const bool a = f(q);
    const std::uint64_t misses = f.placementMisses();
    // The group turned by psi about the world origin and moved by (dx, dy).
    const double psi = rng.uniform(-kPi, kPi), dx = rng.uniform(-5, 5), dy = rng.uniform(-5, 5);
    const Eigen::Rotation2Dd R(psi);
    VecX m = q;
    m.head<2>() = R * q.head<2>() + Vec2(dx, dy);
    m[sys.yawIndex()] = wrapAngle(q[sys.yawIndex()] + psi);
    for (int c = 0; c < sys.numCharacters(); ++c) {
      const int b = sys.baseIndex(c);
      m.segment<2>(b) = R * q.segment<2>(b) + Vec2(dx, dy);
      m[b + 2] = wrapAngle(q[b + 2] + psi);
    }
    const bool moved = f(m);
    EXPECT_EQ(a, moved) << "sample " << i;
    ++asked;
    accepted += a;
    // Rounding may put the moved placement in the next cell; nearly always it is the same one.
    EXPECT_LE(f.placementMisses() - misses, 1u);
    // A second test, which has never seen this placement, answers the same.
    if (i % 10 == 0) {
      EXPECT_EQ(fresh(m), moved);
    }
  }
  EXPECT_GT(accepted, 10);
  EXPECT_GT(f.placementHits(), static_cast<std::uint64_t>(asked) / 2);
}

TEST(GraspFeasibility, ShrugLiftsEitherShoulder) {
  const Scene s = scene("office");
  const Character& ch = *s.characters[0].character;
  for (const Arm& arm : ch.arms) {
    const Shrug sh = shrugOf(ch, arm);
    ASSERT_GE(sh.joint, 0) << arm.name;
    EXPECT_EQ(sh.joint, ch.model.joint(arm.joints[0]).parent) << arm.name;
    EXPECT_GT(std::abs(sh.range), 0.05) << arm.name;
    Data d(ch.model);
    forwardKinematics(ch.model, d, ch.rest);
    const double z0 = d.jointFrames[arm.joints[0]].translation().z();
    VecX q = ch.rest;
    q[sh.index] = sh.rest + sh.range;
    forwardKinematics(ch.model, d, q);
    EXPECT_GT(d.jointFrames[arm.joints[0]].translation().z() - z0, 0.01) << arm.name;
  }
}

TEST(GraspFeasibility, RefusesAConfigurationSizeOfAnotherScene) {
  const Scene s = scene("office");
  const GraspFeasibility f(s, library());
  EXPECT_THROW(f(VecX::Zero(3)), Error);
}

/// The office planned with seed 1, for the tests of GENERATEANIMATION itself.
struct PlannedOffice {
  Scene s = scene("office");
  PathPlanning plan{s, [] {
                      PathPlanningOptions o;
                      o.seed = 1;
                      return o;
                    }()};
  bool planned = [this] {
    plan.learn();
    return plan.computePath();
  }();
};

TEST(GenerateAnimation, PreparedControllersAnimateAsFreshOnes) {
  PlannedOffice office;
  PathPlanning& plan = office.plan;
  ASSERT_TRUE(office.planned) << plan.reason();
  const Trajectory& t = plan.sample();
  const Character& boy = plan.space().system().character(0);
  LocomotionControllers controllers(library());
  EXPECT_EQ(controllers.find(boy), nullptr);
  GenerateReport rep;
  const Animation a = generateAnimation(plan.space().system(), t, controllers, rep);
  const LocomotionController* prepared = controllers.find(boy);
  ASSERT_NE(prepared, nullptr);
  const Animation again = generateAnimation(plan.space().system(), t, controllers, rep);
  EXPECT_EQ(controllers.find(boy), prepared) << "the second call reuses the controller";
  const Animation fresh = generateAnimation(plan.space().system(), t, library(), rep);
  const Animation other = generateAnimation(plan.space().system(), t, scaledLibrary(library(), 1.02), rep);
  ASSERT_EQ(a.numFrames(), again.numFrames());
  bool differs = false;
  for (int k = 0; k < a.numFrames(); ++k) {
    EXPECT_TRUE(a.characters[0][k] == again.characters[0][k]) << k;
    EXPECT_TRUE(a.characters[0][k] == fresh.characters[0][k]) << k;
    differs = differs || a.characters[0][k] != other.characters[0][k];
  }
  EXPECT_TRUE(differs) << "another library walks otherwise";
}

TEST(Pipeline, OwnsTheControllersItPrepared) {
  const Scene s = scene("office");
  PipelineOptions o;
  o.planning.seed = 1;
  Pipeline pipe(s, o), other(s, o);
  EXPECT_EQ(pipe.locomotionController(0), nullptr);
  pipe.learn();
  ASSERT_TRUE(pipe.plan()) << pipe.reason();
  ASSERT_TRUE(pipe.animate()) << pipe.reason();
  const LocomotionController* prepared = pipe.locomotionController(0);
  ASSERT_NE(prepared, nullptr);
  ASSERT_TRUE(pipe.resample(2 * s.parameters.fps));
  ASSERT_TRUE(pipe.animate()) << pipe.reason();
  EXPECT_EQ(pipe.locomotionController(0), prepared) << "the next animation reuses it";
  other.learn();
  ASSERT_TRUE(other.plan());
  ASSERT_TRUE(other.animate());
  EXPECT_NE(other.locomotionController(0), prepared) << "each pipeline has its own";
}

TEST(GenerateAnimation, StopsWhenAskedAndPipelineKeepsItsLastAnimation) {
  PlannedOffice office;
  const Scene& s = office.s;
  PathPlanning& plan = office.plan;
  ASSERT_TRUE(office.planned) << plan.reason();
  const Trajectory& t = plan.sample();
  ASSERT_GT(t.frames.size(), 2u * porter::animation::magic::kStopCheckFrames);
  // A stop that never says so changes nothing.
  GenerateReport whole, kept;
  const Animation a = generateAnimation(plan.space().system(), t, library(), whole);
  int asked = 0;
  const Animation b = generateAnimation(plan.space().system(), t, library(), kept, [&] { return ++asked < 0; });
  EXPECT_FALSE(kept.cancelled);
  EXPECT_GT(asked, 2) << "asked between characters and during the grasp loops";
  for (int k = 0; k < a.numFrames(); ++k) EXPECT_TRUE(a.characters[0][k] == b.characters[0][k]) << k;
  // One that says so during the first grasp loop ends it there.
  GenerateReport cut;
  int calls = 0;
  generateAnimation(plan.space().system(), t, library(), cut, [&] { return ++calls >= 3; });
  EXPECT_TRUE(cut.cancelled);
  EXPECT_EQ(calls, 3);

  animation::Pipeline pipe(s, animation::PipelineOptions{});
  pipe.learn();
  ASSERT_TRUE(pipe.plan());
  ASSERT_TRUE(pipe.animate());
  const Animation before = pipe.animation();
  EXPECT_FALSE(pipe.animate([] { return true; }));
  EXPECT_EQ(pipe.reason(), "cancelled");
  EXPECT_EQ(pipe.stage(), animation::PipelineStage::Animated);
  ASSERT_EQ(pipe.animation().numFrames(), before.numFrames());
  EXPECT_TRUE(pipe.animation().characters[0].back() == before.characters[0].back()) << "the last animation stays";
}
