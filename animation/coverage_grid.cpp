#include "animation/coverage_grid.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace porter::animation {

CoverageGrid::CoverageGrid(const std::vector<std::pair<Vec3, Vec3>>& boxes, double cell, long maxCells) {
  if (boxes.empty()) return;
  Vec3 lo = boxes.front().first, hi = boxes.front().second;
  for (const auto& [l, h] : boxes) {
    lo = lo.cwiseMin(l);
    hi = hi.cwiseMax(h);
  }
  const Vec3 size = hi - lo;
  if (maxCells > 0) cell = std::max(cell, std::cbrt(std::max(1e-9, size.prod()) / double(maxCells)));
  cell_ = cell;
  invCell_ = 1 / cell;
  origin_ = lo;
  for (int a = 0; a < 3; ++a) n_[a] = std::max(1, int(std::ceil(size[a] / cell)) + 1);
  const std::size_t sx = n_[0] + 1, sy = n_[1] + 1, sz = n_[2] + 1;
  // Each box adds +-1 at the 8 corners of its cell range; prefix sums along the three axes then give, per
  // cell, how many boxes cover it.
  std::vector<int> d(sx * sy * sz, 0);
  const auto idx = [&](std::size_t i, std::size_t j, std::size_t k) { return (k * sy + j) * sx + i; };
  for (const auto& [l, h] : boxes) {
    const Eigen::Vector3i a = cellOf(l), b = cellOf(h);
    for (int c = 0; c < 8; ++c) {
      const std::size_t i = (c & 1) ? b[0] + 1 : a[0], j = (c & 2) ? b[1] + 1 : a[1], k = (c & 4) ? b[2] + 1 : a[2];
      d[idx(i, j, k)] += (std::popcount(unsigned(c)) % 2) ? -1 : 1;
    }
  }
  for (std::size_t k = 0; k < sz; ++k)
    for (std::size_t j = 0; j < sy; ++j)
      for (std::size_t i = 1; i < sx; ++i) d[idx(i, j, k)] += d[idx(i - 1, j, k)];
  for (std::size_t k = 0; k < sz; ++k)
    for (std::size_t j = 1; j < sy; ++j)
      for (std::size_t i = 0; i < sx; ++i) d[idx(i, j, k)] += d[idx(i, j - 1, k)];
  for (std::size_t k = 1; k < sz; ++k)
    for (std::size_t j = 0; j < sy; ++j)
      for (std::size_t i = 0; i < sx; ++i) d[idx(i, j, k)] += d[idx(i, j, k - 1)];
  // Summed volume of "covered" (cell (i, j, k) stored at (i + 1, j + 1, k + 1)).
  sum_.assign(sx * sy * sz, 0);
  for (std::size_t k = 1; k < sz; ++k)
    for (std::size_t j = 1; j < sy; ++j)
      for (std::size_t i = 1; i < sx; ++i)
        sum_[idx(i, j, k)] = (d[idx(i - 1, j - 1, k - 1)] > 0) + sum_[idx(i - 1, j, k)] + sum_[idx(i, j - 1, k)] +
                             sum_[idx(i, j, k - 1)] - sum_[idx(i - 1, j - 1, k)] - sum_[idx(i - 1, j, k - 1)] -
                             sum_[idx(i, j - 1, k - 1)] + sum_[idx(i - 1, j - 1, k - 1)];
}

Eigen::Vector3i CoverageGrid::cellOf(const Vec3& p) const {
  Eigen::Vector3i c;
  for (int a = 0; a < 3; ++a) {
    // Clamped first, so that the truncation below is a floor (and std::floor, a libm call, stays out).
    const double x = std::clamp((p[a] - origin_[a]) * invCell_ + 1, 0.0, double(n_[a] + 1));
    c[a] = int(x) - 1;
  }
  return c;
}

long CoverageGrid::count(const Vec3& lo, const Vec3& hi) const {
  if (empty()) return 0;
  Eigen::Vector3i a = cellOf(lo), b = cellOf(hi);
  for (int i = 0; i < 3; ++i) {
    a[i] = std::max(a[i], 0);
    b[i] = std::min(b[i], n_[i] - 1);
    if (a[i] > b[i]) return 0;
  }
  return at(b[0] + 1, b[1] + 1, b[2] + 1) - at(a[0], b[1] + 1, b[2] + 1) - at(b[0] + 1, a[1], b[2] + 1) -
         at(b[0] + 1, b[1] + 1, a[2]) + at(a[0], a[1], b[2] + 1) + at(a[0], b[1] + 1, a[2]) +
         at(b[0] + 1, a[1], a[2]) - at(a[0], a[1], a[2]);
}

bool CoverageGrid::contains(const Vec3& lo, const Vec3& hi) const {
  if (empty()) return false;
  const Eigen::Vector3i a = cellOf(lo), b = cellOf(hi);
  long cells = 1;
  for (int i = 0; i < 3; ++i) {
    if (a[i] < 0 || b[i] >= n_[i]) return false;  // reaches outside the grid, which covers nothing there
    cells *= b[i] - a[i] + 1;
  }
  return count(lo, hi) == cells;
}

}  // namespace porter::animation
