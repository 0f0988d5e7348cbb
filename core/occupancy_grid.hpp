#pragma once
// Which cells of a regular grid over the environment hold some triangle, kept as a summed-volume table so that
// "does this box meet any cell that does?" costs eight look-ups whatever the box's size. A no is exact: no
// triangle's box meets the query box, so no collision query there needs the BVH. Most of the planner's and the
// animation's queries are of boxes in free space (an object carried through a room), where walking a BVH of
// 150 k triangles from its root costs thousands of instructions to find nothing.
#include <cstdint>
#include <vector>

#include "core/math.hpp"

namespace porter {

class OccupancyGrid {
public:
  /// Most cells a grid may have (4 bytes each), and the smallest cell edge (m): the edge grows with the scene.
  static constexpr double kMaxCells = 4e6;
  static constexpr double kMinCell = 0.05;

  OccupancyGrid() = default;
  /// Cells of the box [lo, hi] (the triangles' bounds); mark() them, then seal().
  OccupancyGrid(const Vec3& lo, const Vec3& hi);
  /// Marks every cell the box [lo, hi] meets.
  void mark(const Vec3& lo, const Vec3& hi);
  /// Turns the marks into the summed-volume table; no mark() after.
  void seal();
  /// True when no marked cell meets [lo, hi] (sealed grids only; an empty grid is free everywhere).
  bool free(const Vec3& lo, const Vec3& hi) const;

  double cell() const { return cell_; }
  long cells() const { return long(nx_) * ny_ * nz_; }

private:
  // Cell range [i0, i1] on each axis of the box, clamped; false when the box misses the grid (asked for every
  // body of every collision query: inline, and a product by the inverse cell edge, not a division).
  bool range(const Vec3& lo, const Vec3& hi, int i0[3], int i1[3]) const {
    const int n[3] = {nx_, ny_, nz_};
    for (int a = 0; a < 3; ++a) {
      const double l = (lo[a] - origin_[a]) * inverse_, h = (hi[a] - origin_[a]) * inverse_;
      if (!(h >= 0) || !(l < n[a])) return false;  // NaN boxes miss too
      i0[a] = l > 0 ? int(l) : 0;  // truncation is floor for l > 0
      i1[a] = h < n[a] - 1 ? int(h) : n[a] - 1;
    }
    return true;
  }
  std::size_t at(int x, int y, int z) const { return (std::size_t(z) * (ny_ + 1) + y) * (nx_ + 1) + x; }

  Vec3 origin_ = Vec3::Zero();
  double cell_ = 1, inverse_ = 1;
  int nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<std::uint32_t> table_;  // (nx+1)(ny+1)(nz+1): marks, then prefix sums shifted by one cell
  bool sealed_ = false;
};

}  // namespace porter
