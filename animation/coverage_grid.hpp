#pragma once
// A voxel grid of the cells that a set of axis-aligned boxes covers, for culling the static environment to where
// an animation moves (animation/body_world): "does this box meet a covered cell" decides which triangles to keep,
// "are all of this box's cells covered" whether a query may rely on the kept ones. Both are O(1) (summed-volume
// table).
#include <vector>

#include "core/math.hpp"

namespace porter::animation {

class CoverageGrid {
public:
  /// boxes: (lo, hi) pairs, world frame, metres. cell: the cell edge (metres, > 0); with maxCells > 0 it grows
  /// so that the grid has at most about that many cells.
  CoverageGrid(const std::vector<std::pair<Vec3, Vec3>>& boxes, double cell, long maxCells = 0);

  /// True when some covered cell meets the box [lo, hi].
  bool touches(const Vec3& lo, const Vec3& hi) const { return count(lo, hi) > 0; }
  /// True when every cell that meets [lo, hi] is covered (so the box lies inside the covered union).
  bool contains(const Vec3& lo, const Vec3& hi) const;
  bool empty() const { return n_[0] == 0; }
  double cell() const { return cell_; }

private:
  // Covered cells in the cell range [a, b] (inclusive, clamped to the grid).
  long count(const Vec3& lo, const Vec3& hi) const;
  long at(int i, int j, int k) const { return sum_[(std::size_t(k) * (n_[1] + 1) + j) * (n_[0] + 1) + i]; }
  Eigen::Vector3i cellOf(const Vec3& p) const;

  Vec3 origin_ = Vec3::Zero();
  double cell_ = 1, invCell_ = 1;
  int n_[3] = {0, 0, 0};
  std::vector<int> sum_;  // (n+1)^3 summed-volume table of covered cells, zero first row/column/slab
};

}  // namespace porter::animation
