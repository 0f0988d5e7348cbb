// Bezier steering for mannequins (paper §5.1): forward walking, headings matched at the ends, and an
// arc-length parameterisation that agrees with the curve.
#include "planner/steering/bezier_steering.hpp"

#include "core/error.hpp"
#include "core/math.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace porter;
using namespace porter::planner;

namespace {

PlanarConfig randomConfig(Rng& rng) { return {rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-kPi, kPi)}; }

}  // namespace

TEST(BezierSteering, ControlPointsFollowTheHeadings) {
  const BezierPath p = bezierSteer({1, 2, kPi / 2}, {4, 5, 0}, 0.5);
  const auto& c = p.controlPoints();
  EXPECT_TRUE(c[0].isApprox(Vec2(1, 2)));
  EXPECT_TRUE(c[1].isApprox(Vec2(1, 2.5)));
  EXPECT_TRUE(c[2].isApprox(Vec2(3.5, 5)));
  EXPECT_TRUE(c[3].isApprox(Vec2(4, 5)));
}

TEST(BezierSteering, EndsAndEndHeadingsMatch) {
  Rng rng(1);
  for (int i = 0; i < 500; ++i) {
    const PlanarConfig a = randomConfig(rng), b = randomConfig(rng);
    const BezierPath p = bezierSteer(a, b, rng.uniform(0.2, 1.5));
    const PlanarConfig s = p.start(), e = p.end();
    EXPECT_NEAR(s.x, a.x, 1e-12);
    EXPECT_NEAR(s.y, a.y, 1e-12);
    EXPECT_NEAR(wrapAngle(s.theta - a.theta), 0, 1e-12);
    EXPECT_NEAR(e.x, b.x, 1e-12);
    EXPECT_NEAR(e.y, b.y, 1e-12);
    EXPECT_NEAR(wrapAngle(e.theta - b.theta), 0, 1e-12);
  }
}

// The mannequin faces where it walks: motion between nearby points is along the heading, at unit speed.
TEST(BezierSteering, WalksForwardAtUnitSpeed) {
  Rng rng(2);
  for (int i = 0; i < 200; ++i) {
    const BezierPath p = bezierSteer(randomConfig(rng), randomConfig(rng), rng.uniform(0.2, 1.5));
    const double L = p.length(), e = 1e-6;
    for (int k = 1; k < 200; ++k) {
      const double s = L * k / 200;
      const PlanarConfig c = p.eval(s), c0 = p.eval(s - e), c1 = p.eval(s + e);
      EXPECT_TRUE(p.forwardAt(s));
      const double dx = (c1.x - c0.x) / (2 * e), dy = (c1.y - c0.y) / (2 * e);
      EXPECT_GT(dx * std::cos(c.theta) + dy * std::sin(c.theta), 0);
      EXPECT_NEAR(std::hypot(dx, dy), 1.0, 1e-4);
    }
  }
}

TEST(BezierSteering, ArcLengthIsMonotoneAndConsistent) {
  Rng rng(3);
  for (int i = 0; i < 100; ++i) {
    const PlanarConfig a = randomConfig(rng), b = randomConfig(rng);
    const BezierPath p = bezierSteer(a, b, rng.uniform(0.2, 1.5));
    const double L = p.length();
    EXPECT_GE(L, std::hypot(b.x - a.x, b.y - a.y) - 1e-12);

    // A fine polyline in the Bezier parameter, independent of the table.
    double polyline = 0;
    for (int k = 0; k < 100000; ++k) polyline += (p.point((k + 1) / 1e5) - p.point(k / 1e5)).norm();
    EXPECT_NEAR(L, polyline, 1e-7 * L);

    double previousU = -1, chords = 0;
    PlanarConfig previous = p.eval(0);
    for (int k = 1; k <= 1000; ++k) {
      const double s = L * k / 1000;
      const double u = p.parameterAt(s);
      EXPECT_GT(u, previousU);
      previousU = u;
      const PlanarConfig c = p.eval(s);
      const double chord = std::hypot(c.x - previous.x, c.y - previous.y);
      EXPECT_LE(chord, L / 1000 + 1e-9);
      chords += chord;
      previous = c;
    }
    // Each chord of an arc h cuts the corner by at most h (kappa_max h)^2 / 24.
    const double kh = p.maxCurvature() * L / 1000;
    EXPECT_LE(chords, L + 1e-9);
    EXPECT_GE(chords, L * (1 - kh * kh / 24) - 1e-9);
  }
}

TEST(BezierSteering, CurvatureMatchesTheHeadingAndIsBounded) {
  Rng rng(4);
  for (int i = 0; i < 100; ++i) {
    const BezierPath p = bezierSteer(randomConfig(rng), randomConfig(rng), rng.uniform(0.2, 1.5));
    const double L = p.length(), e = 1e-6;
    for (int k = 1; k < 100; ++k) {
      const double s = L * k / 100, kappa = p.curvature(s);
      EXPECT_LE(std::abs(kappa), p.maxCurvature() * (1 + 1e-9));
      const double dtheta = wrapAngle(p.eval(s + e).theta - p.eval(s - e).theta) / (2 * e);
      EXPECT_NEAR(dtheta, kappa, 1e-4 * (1 + std::abs(kappa)));
    }
  }
}

TEST(BezierSteering, StraightAheadIsAStraightLine) {
  const BezierPath p = bezierSteer({0, 0, 0}, {5, 0, 0}, 1.0);
  EXPECT_NEAR(p.length(), 5, 1e-12);
  EXPECT_EQ(p.maxCurvature(), 0);
  const PlanarConfig m = p.eval(2);
  EXPECT_NEAR(m.x, 2, 1e-12);
  EXPECT_NEAR(m.y, 0, 1e-12);
}

TEST(BezierSteering, TurningLeftHasPositiveCurvature) {
  const BezierPath p = bezierSteer({0, 0, 0}, {2, 2, kPi / 2}, 1.0);
  for (int k = 1; k < 10; ++k) EXPECT_GT(p.curvature(p.length() * k / 10), 0);
  EXPECT_LT(p.maxCurvature(), 10);
}

// A goal straight behind forces the curve to stop and come back: a cusp the mannequin cannot walk.
TEST(BezierSteering, CuspHasInfiniteCurvature) {
  EXPECT_EQ(bezierSteer({0, 0, 0}, {0, 0, 0}, 0.5).maxCurvature(), INFINITY);
  EXPECT_EQ(bezierSteer({0, 0, 0}, {-1, 0, 0}, 0.5).maxCurvature(), INFINITY);
}

TEST(BezierSteering, ReversedIsTheSameCurveWalkedBackwards) {
  const BezierPath p = bezierSteer({0, 0, 0}, {2, 1, 0.5}, 0.8);
  const auto q = p.reversed();
  EXPECT_DOUBLE_EQ(q->length(), p.length());
  const double s = 0.3 * p.length();
  const PlanarConfig a = q->eval(s), b = p.eval(p.length() - s);
  EXPECT_DOUBLE_EQ(a.x, b.x);
  EXPECT_DOUBLE_EQ(a.theta, b.theta);
  EXPECT_FALSE(q->forwardAt(s));
  EXPECT_DOUBLE_EQ(q->curvature(s), -p.curvature(p.length() - s));
  const auto back = q->reversed();
  EXPECT_TRUE(back->forwardAt(s));
}

TEST(BezierSteering, RefusesBadHandle) {
  EXPECT_THROW(bezierSteer({0, 0, 0}, {1, 0, 0}, 0.0), porter::Error);
  EXPECT_THROW(BezierSteering(-1.0), porter::Error);
  EXPECT_NO_THROW(BezierSteering(0.5).steer({0, 0, 0}, {1, 1, 1}));
}
