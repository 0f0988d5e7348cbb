#pragma once
// The velocity space of the locomotion controller (paper §3.2.2, Fig. 1, after Pettré & Laumond 2005): every
// clip of the motion library is a point (v, omega) of its mean linear and angular velocities; the points are
// structured into a Delaunay triangulation (Qhull) and a wanted (v, omega) is synthesised from the three clips
// of the triangle that contains it, weighted by its barycentric coordinates (a 3 x 3 linear system: the
// weights sum to one and the weighted points equal the query). A query outside the hull is projected onto the
// hull's nearest point. Libraries of one clip, two clips or collinear clips use the nearest clip or the nearest
// segment instead of triangles.
#include <array>
#include <vector>

#include "core/math.hpp"

namespace porter::animation {

/// A clip's place in the velocity space.
struct VelocityPoint {
  double v = 0;      ///< m/s
  double omega = 0;  ///< rad/s, left (counter-clockwise) positive
};

/// The clips to blend for one query.
struct BlendWeights {
  std::array<int, 3> clip{-1, -1, -1};      ///< point (clip) indices; the first `count` are valid
  std::array<double, 3> weight{0, 0, 0};    ///< non-negative, summing to one
  int count = 0;
  bool outside = false;   ///< the query lies outside the library's hull (it was projected)
  double distance = 0;    ///< from the query to the point used, in the scaled plane (0 inside)
  VelocityPoint used;     ///< the query, or its projection onto the hull
};

struct VelocitySpaceOptions {
  /// omega is multiplied by this (m/s per rad/s) before triangulating and measuring distances, so that a turn
  /// rate and a speed can be compared; 1: one rad/s counts as one m/s.
  double omegaScale = 1.0;
  /// Points closer than this (scaled plane) are one point, and a query this close to the hull is inside.
  double tolerance = 1e-6;
};

class VelocitySpace {
public:
  /// Builds the triangulation. Throws porter::Error if there is no point or a point is not finite.
  explicit VelocitySpace(std::vector<VelocityPoint> points, const VelocitySpaceOptions& opt = {});

  /// The clips and weights for (v, omega). Allocation-free and const.
  BlendWeights locate(double v, double omega) const;

  int size() const { return static_cast<int>(points_.size()); }
  const std::vector<VelocityPoint>& points() const { return points_; }
  /// Delaunay triangles (point indices, counter-clockwise); empty for a degenerate library.
  const std::vector<std::array<int, 3>>& triangles() const { return triangles_; }
  /// Boundary edges of the hull (point indices); for a degenerate library the segments between neighbours.
  const std::vector<std::array<int, 2>>& hullEdges() const { return hull_; }
  /// True when the points are fewer than three or collinear (no triangle).
  bool degenerate() const { return triangles_.empty(); }

private:
  Vec2 scaled(double v, double omega) const { return {v, omega * opt_.omegaScale}; }
  void triangulate(const std::vector<int>& unique);
  BlendWeights nearestOnEdges(const Vec2& q) const;

  VelocitySpaceOptions opt_;
  std::vector<VelocityPoint> points_;
  std::vector<Vec2> xy_;                       // scaled points
  std::vector<std::array<int, 3>> triangles_;
  std::vector<Eigen::Matrix3d> inverse_;       // per triangle: the barycentric system's inverse
  std::vector<std::array<int, 2>> hull_;
};

}  // namespace porter::animation
