// The caching decorators against the pieces they wrap: on random configurations and local paths of shipped
// scenes, a cached validator answers what the uncached one answers, asks its inner pieces less, and forgets when
// the world or the filter changes. The steering cache hands back the same path object with the same numbers.
#include <gtest/gtest.h>

#include <cmath>

#include "core/paths.hpp"
#include "core/scene_check.hpp"
#include "core/scene_json.hpp"
#include "planner/cache_generation.hpp"
#include "planner/caching_configuration_validator.hpp"
#include "planner/caching_motion_validator.hpp"
#include "planner/caching_steering.hpp"
#include "planner/composite_steering.hpp"
#include "planner/guided_sampler.hpp"
#include "planner/reduced_configuration_validator.hpp"
#include "planner/reduced_motion_validator.hpp"
#include "planner/validity_profiler.hpp"

using namespace porter;
using namespace porter::planner;

namespace {

/// A deterministic filter: refuses a striped tenth of the floor.
bool sameConfiguration(const VecX& a, const VecX& b) { return a == b; }

bool stripes(const VecX& q) { return std::fmod(std::abs(7.0 * q[0] + 3.0 * q[1]), 1.0) < 0.9; }

/// One scene's parts, twice over: plain (nothing remembered) and cached, on one collision world.
struct Parts {
  explicit Parts(const std::string& scene)
      : s(loadScene(dataDir() + "/scenes/" + scene + ".json")),
        sys(s),
        coop(sys),
        world(makeCollisionWorld(s)),
        sampler(sys, coop),
        generation(world.get()),
        plain(s, sys, coop, *world, &plainProfiler),
        inner(s, sys, coop, *world, &profiler),
        cached(inner, generation, &profiler),
        plainMotions(sys, coop, plain, nullptr),
        innerMotions(sys, coop, cached, &profiler),
        cachedMotions(innerMotions, generation, &profiler) {}

  void setFilter(ConfigurationFilter f, double step) {
    plain.setFilter(f);
    inner.setFilter(f);
    plainMotions.setFilterStep(step);
    innerMotions.setFilterStep(step);
    generation.forget();
  }

  Scene s;
  ReducedSystem sys;
  CooperativeSpace coop;
  std::unique_ptr<CollisionWorld> world;
  GuidedSampler sampler;
  ValidityProfiler profiler, plainProfiler;
  CacheGeneration generation;
  ReducedConfigurationValidator plain, inner;
  CachingConfigurationValidator cached;
  ReducedMotionValidator plainMotions, innerMotions;
  CachingMotionValidator cachedMotions;
};

}  // namespace

class CachingValidators : public ::testing::TestWithParam<const char*> {};

TEST_P(CachingValidators, AnswerAsTheUncachedOnes) {
  Parts p(GetParam());
  CompositeSteering steering(p.sys);
  Rng rng(21);
  int valid = 0, invalid = 0, motionsValid = 0, motionsInvalid = 0;
  for (int mode = 0; mode < 3; ++mode) {
    p.setFilter(mode > 0 ? ConfigurationFilter(stripes) : ConfigurationFilter(), mode == 2 ? 0.1 : 0.0);
    std::vector<VecX> seen;
    for (int i = 0; i < 400; ++i) {
      // New samples, and samples asked again (answered from the cache), with and without the filter.
      const VecX q = i % 3 == 2 && !seen.empty() ? seen[rng.uniformInt(0, static_cast<int>(seen.size()) - 1)]
                                                  : p.sampler.sample(rng);
      seen.push_back(q);
      for (bool withFilter : {false, true}) {
        const bool want = p.plain.isValid(q, withFilter);
        ASSERT_EQ(p.cached.isValid(q, withFilter), want) << GetParam() << " mode " << mode << " sample " << i;
        (want ? valid : invalid) += 1;
      }
    }
    std::vector<VecX> free;
    for (const VecX& q : seen)
      if (p.plain.isValid(q)) free.push_back(q);
    ASSERT_GE(free.size(), 10u) << GetParam();
    int pairs = 0;
    for (int i = 0; i < 4000 && pairs < 80; ++i) {
      // Short steps towards another valid sample (as the guide proposes), and whole edges (as the roadmap tries).
      const VecX& a = free[rng.uniformInt(0, static_cast<int>(free.size()) - 1)];
      const VecX& c = free[rng.uniformInt(0, static_cast<int>(free.size()) - 1)];
      VecX b = a + (i % 4 == 0 ? 1.0 : 0.05) * (c - a);
      b[p.sys.yawIndex()] = wrapAngle(b[p.sys.yawIndex()]);
      if (!p.plain.isValid(b) || sameConfiguration(a, b)) continue;
      ++pairs;
      const LocalPathPtr path = steering.steer(a, b);
      for (double step : {0.0, 0.1}) {
        const bool want = p.plainMotions.checkMotion(*path, step);
        ASSERT_EQ(p.cachedMotions.checkMotion(*path, step), want) << GetParam() << " mode " << mode << " pair " << i;
        ASSERT_EQ(p.cachedMotions.checkMotion(*steering.steer(a, b), step), want) << "asked again";
        (want ? motionsValid : motionsInvalid) += 1;
      }
    }
  }
  EXPECT_GT(valid, 20);
  EXPECT_GT(invalid, 20);
  EXPECT_GT(motionsValid, 10);
  EXPECT_GT(motionsInvalid, 10);
  const ValidityProfile& vp = p.profiler.profile();
  EXPECT_GT(vp.pointCacheHits, 0u);
  EXPECT_GT(vp.motionCacheHits, 0u);
  // The cache spares the inner validator's queries and filter calls.
  EXPECT_LT(vp.collisionTests, p.plainProfiler.profile().collisionTests);
  EXPECT_LT(p.inner.filterChecks(), p.plain.filterChecks());
}

INSTANTIATE_TEST_SUITE_P(Scenes, CachingValidators, ::testing::Values("office", "factory", "workout"));

TEST(CachingValidators, ForgetWhenTheGenerationMoves) {
  Parts p("workout");
  Rng rng(5);
  VecX q;  // within the constraints, and colliding
  for (int i = 0; i < 2000; ++i) {
    q = p.sampler.sample(rng);
    if (p.inner.withinConstraints(q) && !p.plain.isValid(q)) break;
  }
  ASSERT_FALSE(p.cached.isValid(q));
  for (int g = 0; g < p.world->numGroups(); ++g) p.world->setEnabled(g, false);
  EXPECT_TRUE(p.cached.isValid(q)) << "an answer survived the world's change";
  p.inner.setFilter([](const VecX&) { return false; });
  EXPECT_TRUE(p.cached.isValid(q)) << "the filter's answers are the cache's until the generation moves";
  p.generation.forget();
  EXPECT_FALSE(p.cached.isValid(q));
  EXPECT_TRUE(p.cached.isValid(q, false)) << "without the filter";
}

TEST(CachingSteering, SamePathObjectSameNumbers) {
  Parts p("office");
  CompositeSteering plain(p.sys);
  CachingSteering cached(plain);
  Rng rng(8);
  for (int i = 0; i < 50; ++i) {
    const VecX a = p.sampler.sample(rng), b = p.sampler.sample(rng);
    const LocalPathPtr x = cached.steer(a, b);
    EXPECT_EQ(cached.steer(a, b).get(), x.get());
    const LocalPathPtr y = plain.steer(a, b);
    EXPECT_NE(y.get(), x.get());
    EXPECT_EQ(x->length(), y->length());
    for (double t : {0.0, 0.3, 1.0}) EXPECT_EQ(x->eval(t), y->eval(t));
  }
}

TEST(ValidityProfiler, CountsWhatTheValidatorsReport) {
  Parts p("office");
  Rng rng(4);
  for (int i = 0; i < 200; ++i) p.cached.isValid(p.sampler.sample(rng));
  const ValidityProfile& vp = p.profiler.profile();
  EXPECT_EQ(vp.collisionTests + vp.constraintRejections + vp.pointCacheHits, 200u);
  EXPECT_GT(vp.collisionRejections + vp.constraintRejections, 0u);
  p.profiler.reset();
  EXPECT_EQ(p.profiler.profile().collisionTests, 0u);
}
