// Geodesic distances over the floor of an L-shaped corridor: along a straight leg they are the straight-line
// distance; round the corner they follow the bend, kept a column's half-width off the inner corner; inside a wall
// or in a pocket cut off from the target there is no distance.
#include <gtest/gtest.h>

#include <cmath>

#include "core/collision_world.hpp"
#include "core/primitives.hpp"
#include "planner/clearance_field.hpp"

using namespace porter;
using namespace porter::planner;

namespace {

// A wall filling the box [lo, hi] (floor plan) from the floor to 2.5 m.
void addWall(CollisionWorld& world, const Vec2& lo, const Vec2& hi) {
  const Vec2 c = 0.5 * (lo + hi), h = 0.5 * (hi - lo);
  world.addStatic(boxMesh(Vec3(h.x(), h.y(), 1.25)), makePose(Vec3(c.x(), c.y(), 1.25)));
}

// Free floor: the leg [0, 4] x [0, 1] and the leg [3, 4] x [0, 4], walled in within [-1, 5]^2, and a closed
// pocket [1, 2] x [2, 3] inside the block between the legs.
void buildL(CollisionWorld& world) {
  addWall(world, Vec2(-1, -1), Vec2(5, 0));   // below both legs
  addWall(world, Vec2(4, 0), Vec2(5, 5));     // right of the second leg
  addWall(world, Vec2(-1, 0), Vec2(0, 5));    // left end of the first leg
  addWall(world, Vec2(0, 4), Vec2(4, 5));     // top end of the second leg
  addWall(world, Vec2(0, 1), Vec2(3, 2));     // the block between the legs, round the pocket
  addWall(world, Vec2(0, 3), Vec2(3, 4));
  addWall(world, Vec2(0, 2), Vec2(1, 3));
  addWall(world, Vec2(2, 2), Vec2(3, 3));
  world.finalize();
}

ClearanceOptions options() {
  ClearanceOptions o;
  o.lo = Vec2(-1, -1);
  o.hi = Vec2(5, 5);
  o.zLow = 0.3;
  o.zHigh = 1.2;
  o.halfWidth = 0.1;
  o.cell = 0.05;
  return o;
}

}  // namespace

TEST(ClearanceField, FollowsAnLShapedCorridor) {
  CollisionWorld world;
  buildL(world);
  const Vec2 target(0.5, 0.5);
  const ClearanceField field(world, options(), target);
  // Along the first leg: the straight line (the grid's 8-neighbour steps are exact along an axis).
  EXPECT_NEAR(field.distance(Vec2(2.5, 0.5)), 2.0, 0.08);
  EXPECT_NEAR(field.distance(Vec2(0.5, 0.5)), 0.0, 0.08);
  // Round the corner: the shortest way passes the inner corner (3, 1) a half-width off, at (3.1, 0.9):
  // 2 * hypot(2.6, 0.4) = 5.261 m, where the straight line is 4.243 m. Grid steps of 8 directions lengthen a
  // segment by at most 8.3 %.
  const double bend = 2 * std::hypot(2.6, 0.4);
  const double d = field.distance(Vec2(3.5, 3.5));
  EXPECT_GE(d, bend - 0.08);
  EXPECT_LE(d, 1.083 * bend + 0.08);
  EXPECT_GT(d, (Vec2(3.5, 3.5) - target).norm() + 0.9);
  // Up the second leg, beyond the corner, the distance keeps growing by the metres walked.
  EXPECT_NEAR(field.distance(Vec2(3.5, 3.5)) - field.distance(Vec2(3.5, 2.5)), 1.0, 0.08);
  // Inside the block and in the closed pocket: no way there.
  EXPECT_EQ(field.distance(Vec2(1.5, 1.5)), ClearanceField::kUnreachable);
  EXPECT_EQ(field.distance(Vec2(1.5, 2.5)), ClearanceField::kUnreachable);
  // Only cells connected to the target were tested: none in the pocket, none in the block's middle.
  const int px = static_cast<int>(std::floor((1.5 - -1.0) / field.cell()));
  const int py = static_cast<int>(std::floor((2.5 - -1.0) / field.cell()));
  EXPECT_FALSE(field.cellFree(px, py));
  EXPECT_LT(field.tests(), static_cast<long>(field.nx()) * field.ny() / 2);
}

TEST(ClearanceField, NarrowPassageIsShutToAWideColumn) {
  // Two rooms joined by a 0.3 m slot: a column of half-width 0.1 passes it, one of 0.2 does not.
  CollisionWorld world;
  addWall(world, Vec2(-1, -1), Vec2(5, 0));
  addWall(world, Vec2(-1, 2), Vec2(5, 3));
  addWall(world, Vec2(-1, 0), Vec2(0, 2));
  addWall(world, Vec2(4, 0), Vec2(5, 2));
  addWall(world, Vec2(1.9, 0), Vec2(2.1, 0.85));  // the partition, open on [0.85, 1.15]
  addWall(world, Vec2(1.9, 1.15), Vec2(2.1, 2));
  world.finalize();
  ClearanceOptions o = options();
  o.hi = Vec2(5, 3);
  const ClearanceField narrow(world, o, Vec2(0.5, 1));
  EXPECT_NEAR(narrow.distance(Vec2(3.5, 1)), 3.0, 0.1);
  o.halfWidth = 0.2;
  const ClearanceField wide(world, o, Vec2(0.5, 1));
  EXPECT_EQ(wide.distance(Vec2(3.5, 1)), ClearanceField::kUnreachable);
  EXPECT_NEAR(wide.distance(Vec2(1.5, 1)), 1.0, 0.08);
}
