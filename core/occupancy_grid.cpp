#include "core/occupancy_grid.hpp"

#include <algorithm>
#include <cmath>

namespace porter {

OccupancyGrid::OccupancyGrid(const Vec3& lo, const Vec3& hi) : origin_(lo) {
  const Vec3 size = (hi - lo).cwiseMax(Vec3::Constant(1e-6));
  cell_ = std::max(kMinCell, std::cbrt(size.prod() / kMaxCells));
  // A flat or thin scene (a floor alone) could still have too many cells along its long sides: grow the cell.
  const auto count = [&](double c) {
    return std::ceil(size.x() / c + 1e-9) * std::ceil(size.y() / c + 1e-9) * std::ceil(size.z() / c + 1e-9);
  };
  while (count(cell_) > kMaxCells) cell_ *= 1.25;
  inverse_ = 1 / cell_;
  nx_ = std::max(1, int(std::ceil(size.x() / cell_ + 1e-9)));
  ny_ = std::max(1, int(std::ceil(size.y() / cell_ + 1e-9)));
  nz_ = std::max(1, int(std::ceil(size.z() / cell_ + 1e-9)));
  table_.assign(std::size_t(nx_ + 1) * (ny_ + 1) * (nz_ + 1), 0);
}

void OccupancyGrid::mark(const Vec3& lo, const Vec3& hi) {
  int i0[3], i1[3];
  if (sealed_ || !range(lo, hi, i0, i1)) return;
  // Cell (x, y, z) lives at (x + 1, y + 1, z + 1): row and column 0 stay zero for the prefix sums.
  for (int z = i0[2]; z <= i1[2]; ++z)
    for (int y = i0[1]; y <= i1[1]; ++y)
      for (int x = i0[0]; x <= i1[0]; ++x) table_[at(x + 1, y + 1, z + 1)] = 1;
}

void OccupancyGrid::seal() {
  if (sealed_) return;
  sealed_ = true;
  for (int z = 1; z <= nz_; ++z)
    for (int y = 1; y <= ny_; ++y)
      for (int x = 1; x <= nx_; ++x) table_[at(x, y, z)] += table_[at(x - 1, y, z)];
  for (int z = 1; z <= nz_; ++z)
    for (int y = 1; y <= ny_; ++y)
      for (int x = 1; x <= nx_; ++x) table_[at(x, y, z)] += table_[at(x, y - 1, z)];
  for (int z = 1; z <= nz_; ++z)
    for (int y = 1; y <= ny_; ++y)
      for (int x = 1; x <= nx_; ++x) table_[at(x, y, z)] += table_[at(x, y, z - 1)];
}

bool OccupancyGrid::free(const Vec3& lo, const Vec3& hi) const {
  if (table_.empty()) return true;
  int i0[3], i1[3];
  if (!range(lo, hi, i0, i1)) return true;
  const int x0 = i0[0], y0 = i0[1], z0 = i0[2], x1 = i1[0] + 1, y1 = i1[1] + 1, z1 = i1[2] + 1;
  // Inclusion–exclusion over the eight corners; unsigned wrap-around cancels exactly.
  const std::uint32_t n = table_[at(x1, y1, z1)] - table_[at(x0, y1, z1)] - table_[at(x1, y0, z1)] -
                          table_[at(x1, y1, z0)] + table_[at(x0, y0, z1)] + table_[at(x0, y1, z0)] +
                          table_[at(x1, y0, z0)] - table_[at(x0, y0, z0)];
  return n == 0;
}

}  // namespace porter
