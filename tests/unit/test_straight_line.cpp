// Straight-line steering for the carried object (paper §5.1).
#include "planner/steering/straight_line.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace porter;
using namespace porter::planner;

namespace {

Quat yawQuat(double yaw) { return Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ())); }

ObjectConfig randomFree(Rng& rng) {
  return {Vec3(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(0, 2)), rng.uniformRotation()};
}

ObjectConfig randomHorizontal(Rng& rng) {
  return {Vec3(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(0, 2)), yawQuat(rng.uniform(-kPi, kPi))};
}

}  // namespace

TEST(StraightLine, EndsAreReached) {
  Rng rng(1);
  for (int i = 0; i < 200; ++i) {
    const bool horizontal = i % 2;
    const ObjectConfig a = horizontal ? randomHorizontal(rng) : randomFree(rng);
    const ObjectConfig b = horizontal ? randomHorizontal(rng) : randomFree(rng);
    for (double t : {0.0, 1.0}) {
      const ObjectConfig c = interpolate(a, b, t, horizontal), want = t == 0 ? a : b;
      EXPECT_LT((c.p - want.p).norm(), 1e-12);
      EXPECT_LT(c.q.angularDistance(want.q), 1e-7);
    }
  }
}

TEST(StraightLine, PositionMovesLinearly) {
  const ObjectConfig a{Vec3(0, 0, 1), Quat::Identity()}, b{Vec3(2, -4, 3), yawQuat(1)};
  EXPECT_TRUE(interpolate(a, b, 0.25, true).p.isApprox(Vec3(0.5, -1, 1.5)));
  EXPECT_TRUE(interpolate(a, b, 0.25, false).p.isApprox(Vec3(0.5, -1, 1.5)));
}

TEST(StraightLine, HorizontalKeepsTheObjectLevel) {
  Rng rng(2);
  for (int i = 0; i < 100; ++i) {
    const ObjectConfig a = randomHorizontal(rng), b = randomHorizontal(rng);
    for (int k = 0; k <= 10; ++k) {
      const Vec3 rpy = matrixToRpy(interpolate(a, b, k / 10.0, true).q.toRotationMatrix());
      EXPECT_NEAR(rpy.x(), 0, 1e-12);
      EXPECT_NEAR(rpy.y(), 0, 1e-12);
    }
  }
  // Roll and pitch given at the ends are dropped, not interpolated.
  const ObjectConfig tilted{Vec3::Zero(), Quat(rpyToMatrix(0.3, -0.2, 1.0))};
  const Vec3 rpy = matrixToRpy(interpolate(tilted, tilted, 0.5, true).q.toRotationMatrix());
  EXPECT_NEAR(rpy.x(), 0, 1e-12);
  EXPECT_NEAR(rpy.y(), 0, 1e-12);
  EXPECT_NEAR(rpy.z(), 1.0, 1e-12);
}

TEST(StraightLine, HorizontalYawTakesTheShorterArc) {
  const double deg = kPi / 180;
  const ObjectConfig a{Vec3::Zero(), yawQuat(170 * deg)}, b{Vec3::Zero(), yawQuat(-170 * deg)};
  // Through 180 degrees, not through 0.
  EXPECT_NEAR(std::abs(yawOf(interpolate(a, b, 0.5, true).q)), kPi, 1e-12);
  EXPECT_NEAR(wrapAngle(yawOf(interpolate(a, b, 0.25, true).q) - 175 * deg), 0, 1e-12);
}

TEST(StraightLine, SlerpTakesTheShorterArcAtConstantRate) {
  Rng rng(3);
  for (int i = 0; i < 200; ++i) {
    const ObjectConfig a = randomFree(rng);
    ObjectConfig b = randomFree(rng);
    if (i % 2) b.q.coeffs() = -b.q.coeffs();  // the same rotation written with the other sign
    const double angle = a.q.angularDistance(b.q);
    ASSERT_LE(angle, kPi + 1e-12);
    for (double t : {0.1, 0.5, 0.8}) {
      const Quat q = interpolate(a, b, t, false).q;
      EXPECT_NEAR(a.q.angularDistance(q), t * angle, 1e-9);
      EXPECT_NEAR(q.angularDistance(b.q), (1 - t) * angle, 1e-9);
    }
  }
}

TEST(StraightLine, DistanceCombinesTranslationAndRotation) {
  Rng rng(4);
  const ObjectConfig a{Vec3(1, 2, 3), yawQuat(0.2)};
  ObjectConfig b{Vec3(4, 6, 3), yawQuat(0.2)};
  EXPECT_NEAR(objectDistance(a, b, 2.0), 5, 1e-12);
  b.q = yawQuat(0.7);
  EXPECT_NEAR(objectDistance(a, b, 2.0), std::hypot(5.0, 1.0), 1e-12);
  EXPECT_NEAR(objectDistance(a, b, 0.0), 5, 1e-12);
  ObjectConfig c = a;
  c.q.coeffs() = -c.q.coeffs();
  EXPECT_NEAR(objectDistance(a, c, 1.0), 0, 1e-7);
  for (int i = 0; i < 100; ++i) {
    const ObjectConfig x = randomFree(rng), y = randomFree(rng);
    EXPECT_NEAR(objectDistance(x, y, 0.5), objectDistance(y, x, 0.5), 1e-12);
  }
}

TEST(StraightLine, PathReversed) {
  Rng rng(5);
  const StraightLinePath path{randomFree(rng), randomFree(rng), false};
  const StraightLinePath back = path.reversed();
  const ObjectConfig p = path.eval(0.3), q = back.eval(0.7);
  EXPECT_LT((p.p - q.p).norm(), 1e-12);
  EXPECT_LT(p.q.angularDistance(q.q), 1e-9);
  EXPECT_NEAR(path.length(1.0), back.length(1.0), 1e-12);
}
