// ReducedSpace's validity with its caches and check order, against a plain step-sampling validator written here
// from the public parts (the composite path, the bounds, the cooperative space, the collision world): on random
// local paths of every shipped scene both must decide alike, and above all the space must never accept a local
// path that the plain validator rejects at one of its sample points.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/paths.hpp"
#include "core/scene_check.hpp"
#include "core/scene_json.hpp"
#include "planner/reduced_space.hpp"

using namespace porter;
using namespace porter::planner;

namespace {

/// A deterministic stand-in for stage II's grasp filter: refuses a striped tenth of the floor.
bool stripes(const VecX& q) { return std::fmod(std::abs(7.0 * q[0] + 3.0 * q[1]), 1.0) < 0.9; }

/// One configuration, every test spelled out and nothing remembered.
bool plainValid(ReducedSpace& space, const VecX& q, bool filtered) {
  const ReducedSystem& sys = space.system();
  if (!sys.withinBounds(q) || !space.cooperative().satisfied(q)) return false;
  if (filtered && !stripes(q)) return false;
  CollisionWorld& w = space.world();
  w.setPose(kSceneObjectGroup, sys.objectPose(q));
  std::vector<GroupId> bounds;
  for (int c = 0; c < sys.numCharacters(); ++c) {
    w.setPose(sceneCharacterGroup(c), basePose(sys.base(q, c)));
    bounds.push_back(sceneCharacterGroup(c));
  }
  if (w.collidesWithEnvironment(kSceneObjectGroup)) return false;
  for (GroupId b : bounds)
    if (w.collidesWithEnvironment(b) || w.collides(b, kSceneObjectGroup)) return false;
  for (std::size_t i = 0; i < bounds.size(); ++i)
    for (std::size_t j = i + 1; j < bounds.size(); ++j)
      if (w.collides(bounds[i], bounds[j])) return false;
  return true;
}

/// The step-sampling validator: every interior sample point at the given step (0: the scene's), the filter at
/// the points filterStep metres apart (0: at every one).
bool plainMotion(ReducedSpace& space, const VecX& a, const VecX& b, double step, bool filtered, double filterStep) {
  const ReducedSystem& sys = space.system();
  if (!sys.forwardFeasible(a, b)) return false;
  const CompositePath path = sys.steer(a, b);
  if (path.tooSharpForMannequins()) return false;
  const int n = space.resolutionSteps(path.length(), step);
  const int stride = filterStep > 0 ? std::max(1, static_cast<int>(std::floor(filterStep * n / path.length()))) : 1;
  for (int i = 1; i < n; ++i)
    if (!plainValid(space, path.eval(static_cast<double>(i) / n), filtered && i % stride == 0)) return false;
  return true;
}

/// The whole group moved rigidly: the object by up to 0.15 m and 0.15 rad about its centre, every base with it.
VecX rigidStep(const ReducedSystem& sys, const VecX& a, Rng& rng) {
  const double turn = rng.uniform(-0.15, 0.15);
  const Vec2 shift(rng.uniform(-0.15, 0.15), rng.uniform(-0.15, 0.15));
  VecX b = a;
  const Vec2 centre = a.head<2>();
  b.head<2>() = centre + shift;
  b[sys.yawIndex()] = wrapAngle(sys.yaw(a) + turn);
  for (int c = 0; c < sys.numCharacters(); ++c) {
    const int i = sys.baseIndex(c);
    b.segment<2>(i) = centre + shift + Eigen::Rotation2Dd(turn) * (a.segment<2>(i) - centre);
    b[i + 2] = wrapAngle(a[i + 2] + turn);
  }
  return b;
}

class Validator : public ::testing::TestWithParam<const char*> {};

TEST_P(Validator, NoFalseAcceptsOnRandomLocalPaths) {
  const Scene s = loadScene(dataDir() + "/scenes/" + GetParam() + ".json");
  ReducedSpace space(s);
  Rng rng(11);
  int accepted = 0, rejected = 0, pairs = 0;
  // No filter; the filter at every point; the filter every 0.1 m (as the pipeline asks its grasp filter).
  for (int mode = 0; mode < 3; ++mode) {
    const bool filtered = mode > 0;
    const double filterStep = mode == 2 ? 0.1 : 0.0;
    space.setFilter(filtered ? ConfigurationFilter(stripes) : ConfigurationFilter());
    space.setFilterStep(filterStep);
    for (int tries = 0; tries < 8000 && pairs < 120 * (mode + 1); ++tries) {
      const VecX a = space.sample(rng);
      if (!plainValid(space, a, filtered)) continue;
      // Short steps of the rigid group (as the guide search takes) and edges to another sample (as the roadmap
      // tries), at the scene's step and at the guide search's coarser one.
      VecX b = tries % 5 == 0 ? space.sample(rng) : rigidStep(space.system(), a, rng);
      if (!plainValid(space, b, filtered)) continue;
      ++pairs;
      for (double step : {0.0, 0.1}) {
        const bool plain = plainMotion(space, a, b, step, filtered, filterStep);
        const bool fast = space.checkMotionAt(a, b, step);
        // Never a false accept; and no false reject either (the validator decides as the plain one does).
        ASSERT_EQ(fast, plain) << GetParam() << (filtered ? " filtered" : "") << " filter step " << filterStep << " step "
                              << step << " pair " << pairs;
        EXPECT_EQ(space.checkMotionAt(a, b, step), plain) << "the cached answer differs";
        (plain ? accepted : rejected) += 1;
      }
      // Every sample point on its own agrees too (some of them now answered from the cache).
      const CompositePath path = space.system().steer(a, b);
      for (int k = 1; k < 8; ++k) {
        const VecX q = path.eval(k / 8.0);
        ASSERT_EQ(space.isValid(q), plainValid(space, q, filtered));
      }
    }
  }
  EXPECT_GE(pairs, 200) << "too few valid pairs to compare";
  EXPECT_GT(accepted, 10);
  EXPECT_GT(rejected, 10);
  EXPECT_GT(space.profile().pointCacheHits, 0u);
  EXPECT_GT(space.profile().motionCacheHits, 0u);
}

INSTANTIATE_TEST_SUITE_P(Scenes, Validator,
                         ::testing::Values("office", "factory", "columns", "living_room", "workout"));

TEST(ValidatorCache, ForgetsWhenTheFilterOrTheWorldChanges) {
  const Scene s = loadScene(dataDir() + "/scenes/workout.json");
  ReducedSpace space(s);
  Rng rng(5);
  // A configuration inside the cooperative space that collides with something.
  VecX q;
  for (int i = 0; i < 2000; ++i) {
    q = space.sample(rng);
    if (space.system().withinBounds(q) && space.cooperative().satisfied(q) && !space.isValid(q)) break;
  }
  ASSERT_FALSE(space.isValid(q));
  for (int g = 0; g < space.world().numGroups(); ++g) space.world().setEnabled(g, false);
  EXPECT_TRUE(space.isValid(q)) << "a cached answer survived disabling every group";
  space.setFilter([](const VecX&) { return false; });
  EXPECT_FALSE(space.isValid(q)) << "a cached answer survived a new filter";
  space.setFilter({});
  EXPECT_TRUE(space.isValid(q));
  for (int g = 0; g < space.world().numGroups(); ++g) space.world().setEnabled(g, true);
  EXPECT_FALSE(space.isValid(q));
}

}  // namespace
