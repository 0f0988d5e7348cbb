// The environment's occupancy table: a box is free exactly when it meets no marked box (to the grid's cells:
// never free when it meets one), whatever its size, on grids sized by scenes from a room to a hall.
#include <gtest/gtest.h>

#include "core/math.hpp"
#include "core/occupancy_grid.hpp"

using namespace porter;

namespace {

bool overlap(const Vec3& alo, const Vec3& ahi, const Vec3& blo, const Vec3& bhi) {
  return (alo.array() <= bhi.array()).all() && (blo.array() <= ahi.array()).all();
}

Vec3 randomIn(Rng& rng, const Vec3& lo, const Vec3& hi) {
  return Vec3(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()), rng.uniform(lo.z(), hi.z()));
}

}  // namespace

TEST(OccupancyGrid, FreeOnlyWhereNoMarkedBoxIs) {
  for (const Vec3& extent : {Vec3(6, 5, 3), Vec3(80, 40, 12), Vec3(20, 20, 0.02)}) {
    Rng rng(5);
    const Vec3 lo = Vec3(-1, 2, 0), hi = lo + extent;
    OccupancyGrid grid(lo, hi);
    EXPECT_LE(grid.cells(), long(OccupancyGrid::kMaxCells));
    std::vector<std::pair<Vec3, Vec3>> marked;
    for (int i = 0; i < 60; ++i) {
      const Vec3 a = randomIn(rng, lo, hi), b = a + randomIn(rng, Vec3::Zero(), extent / 20);
      marked.push_back({a, b.cwiseMin(hi)});
      grid.mark(marked.back().first, marked.back().second);
    }
    grid.seal();
    int free = 0, nearMiss = 0;
    for (int i = 0; i < 3000; ++i) {
      const Vec3 a = randomIn(rng, lo - extent / 10, hi), b = a + randomIn(rng, Vec3::Zero(), extent / (i % 2 ? 4 : 40));
      bool meets = false;
      for (const auto& [mlo, mhi] : marked) meets = meets || overlap(a, b, mlo, mhi);
      const bool f = grid.free(a, b);
      if (meets) {
        ASSERT_FALSE(f) << "query " << i << " meets a marked box";
      }
      free += f;
      nearMiss += !meets && !f;  // the cells' price: near a mark without meeting it
    }
    EXPECT_GT(free, 300) << extent.transpose();
    EXPECT_LT(nearMiss, free) << extent.transpose();
  }
}

TEST(OccupancyGrid, BoxesOutsideOrEmptyGridsAreFree) {
  OccupancyGrid empty;
  EXPECT_TRUE(empty.free(Vec3::Zero(), Vec3::Ones()));
  OccupancyGrid grid(Vec3::Zero(), Vec3::Constant(2));
  grid.mark(Vec3::Constant(0.9), Vec3::Constant(1.1));
  grid.seal();
  EXPECT_FALSE(grid.free(Vec3::Constant(-5), Vec3::Constant(5)));  // a box holding the whole grid
  EXPECT_TRUE(grid.free(Vec3::Constant(3), Vec3::Constant(4)));
  EXPECT_TRUE(grid.free(Vec3::Constant(-4), Vec3::Constant(-3)));
  EXPECT_TRUE(grid.free(Vec3::Zero(), Vec3::Constant(0.5)));
  EXPECT_FALSE(grid.free(Vec3::Constant(1.05), Vec3::Constant(1.06)));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(grid.free(Vec3::Constant(nan), Vec3::Constant(nan)));
}
