// SteeringMemo hands back the steering method's own curve, moved: the same points to 1e-8 m wherever the motion
// happens in the plane, the goal reached, and a motion asked again (moved rigidly) answered from memory.
#include <gtest/gtest.h>

#include <cmath>

#include "core/math.hpp"
#include "planner/steering/bezier_steering.hpp"
#include "planner/steering/reeds_shepp.hpp"
#include "planner/steering/steering_memo.hpp"
#include "planner/steering/steering_registry.hpp"

using namespace porter;
using namespace porter::planner;

namespace {

PlanarConfig randomConfig(Rng& rng) { return {rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-kPi, kPi)}; }

/// True when the two curves agree everywhere (positions to 1e-7 m, headings to 1e-5 rad: the goal is rounded to
/// 1e-9, and a tight turn magnifies that in the heading).
bool sameCurve(const PlanarPath& a, const PlanarPath& b) {
  for (int k = 0; k <= 20; ++k) {
    const double s = a.length() * k / 20;
    const PlanarConfig p = a.eval(s), q = b.eval(s);
    if (std::hypot(p.x - q.x, p.y - q.y) > 1e-7 || std::abs(wrapAngle(p.theta - q.theta)) > 1e-5) return false;
    if (k > 0 && k < 20 && a.forwardAt(s) != b.forwardAt(s)) return false;
  }
  return true;
}

}  // namespace

TEST(SteeringMemo, SameCurvesAsTheMethodItRemembers) {
  for (const char* name : {"reeds_shepp", "bezier", "straight_line"}) {
    const SteeringMethod* m = findSteeringMethod(name);
    ASSERT_NE(m, nullptr) << name;
    EXPECT_TRUE(m->rigid) << name;
    SteeringContext ctx;
    ctx.turningRadius = 0.6;
    const auto plain = m->make(ctx);
    SteeringMemo memo(m->make(ctx));
    Rng rng(3);
    int same = 0;
    for (int i = 0; i < 200; ++i) {
      const PlanarConfig a = randomConfig(rng), b = randomConfig(rng);
      const auto p = plain->steer(a, b), q = memo.steer(a, b);
      // Always as short; the very curve unless two Reeds–Shepp words tie, when rounding may pick the other.
      EXPECT_NEAR(p->length(), q->length(), 1e-8) << name << " motion " << i;
      same += sameCurve(*p, *q);
      const PlanarConfig e = q->end();
      EXPECT_NEAR(std::hypot(e.x - b.x, e.y - b.y), 0, 1e-8) << name << " motion " << i;
    }
    EXPECT_GE(same, std::string(name) == "reeds_shepp" ? 180 : 200) << name;
    EXPECT_EQ(memo.hits(), 0u) << name << ": random motions don't repeat";
  }
}

TEST(SteeringMemo, ARigidlyMovedMotionIsRemembered) {
  SteeringMemo memo(std::make_unique<ReedsSheppSteering>(0.5));
  const PlanarConfig a{0.3, -0.2, 0.4}, b{1.1, 0.5, -0.3};
  const auto first = memo.steer(a, b);
  Rng rng(9);
  for (int i = 0; i < 50; ++i) {
    // The same motion turned by psi about the origin and moved by (dx, dy).
    const double psi = rng.uniform(-kPi, kPi), dx = rng.uniform(-20, 20), dy = rng.uniform(-20, 20);
    auto move = [&](const PlanarConfig& c) {
      return PlanarConfig{std::cos(psi) * c.x - std::sin(psi) * c.y + dx, std::sin(psi) * c.x + std::cos(psi) * c.y + dy,
                          wrapAngle(c.theta + psi)};
    };
    const auto moved = memo.steer(move(a), move(b));
    const auto direct = ReedsSheppSteering(0.5).steer(move(a), move(b));
    EXPECT_NEAR(direct->length(), moved->length(), 1e-8);
    EXPECT_TRUE(sameCurve(*direct, *moved)) << "move " << i;
  }
  EXPECT_GE(memo.hits(), 45u);  // a few land across a rounding boundary
  EXPECT_LE(memo.misses(), 6u);
}
