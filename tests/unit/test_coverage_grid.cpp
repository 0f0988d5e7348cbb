// The voxel coverage of a set of boxes that culls the environment (animation/body_world): a box meets the
// covered cells or lies inside them.
#include <gtest/gtest.h>

#include <cmath>

#include "animation/coverage_grid.hpp"

using namespace porter;
using namespace porter::animation;

TEST(CoverageGrid, TouchesAndContainsFollowTheBoxes) {
  // Two unit boxes side by side along x with a gap of 1 m: [0, 1] and [2, 3] (y, z in [0, 1]).
  const CoverageGrid g({{Vec3(0, 0, 0), Vec3(1, 1, 1)}, {Vec3(2, 0, 0), Vec3(3, 1, 1)}}, 0.1);
  EXPECT_TRUE(g.contains(Vec3(0.2, 0.2, 0.2), Vec3(0.8, 0.8, 0.8)));
  EXPECT_TRUE(g.touches(Vec3(0.9, 0.5, 0.5), Vec3(1.9, 0.6, 0.6)));
  EXPECT_FALSE(g.contains(Vec3(0.9, 0.5, 0.5), Vec3(2.1, 0.6, 0.6)));  // crosses the gap
  EXPECT_FALSE(g.touches(Vec3(1.25, 0.2, 0.2), Vec3(1.75, 0.8, 0.8)));  // inside the gap
  EXPECT_FALSE(g.touches(Vec3(0, 0, 5), Vec3(3, 1, 6)));                // above everything
  EXPECT_FALSE(g.contains(Vec3(-1, 0.2, 0.2), Vec3(0.5, 0.8, 0.8)));     // leaves the grid
  EXPECT_TRUE(g.contains(Vec3(2.1, 0.1, 0.1), Vec3(2.9, 0.9, 0.9)));
}

TEST(CoverageGrid, CellGrowsToTheLimit) {
  const CoverageGrid g({{Vec3(0, 0, 0), Vec3(100, 100, 10)}}, 0.1, 1000);
  EXPECT_NEAR(g.cell(), std::cbrt(100.0), 1e-9);  // 1e5 m^3 over 1000 cells
  EXPECT_TRUE(g.contains(Vec3(1, 1, 1), Vec3(99, 99, 9)));
  EXPECT_TRUE(CoverageGrid({}, 0.1).empty());
}
