#pragma once
// Cubic Bezier steering for the mannequins (paper §5.1): control points are the start position, the
// start moved a user distance d along its heading, the goal moved d backwards along its heading, and
// the goal. The mannequin walks forwards and faces the tangent, so the heading is continuous at the
// ends where consecutive local paths meet.
#include "core/math.hpp"
#include "planner/steering/local_path.hpp"

#include <array>
#include <vector>

namespace porter::planner {

/// A planar cubic Bezier curve evaluated by arc length. The heading is the tangent direction; the
/// path is always walked forwards.
class BezierPath final : public PlanarPath {
public:
  /// controlPoints: P0..P3, metres. Precomputes an arc-length table.
  explicit BezierPath(const std::array<Vec2, 4>& controlPoints);

  double length() const override { return cumulative_.back(); }
  PlanarConfig eval(double s) const override;
  bool forwardAt(double) const override { return true; }
  /// Signed curvature (1/m, positive turning left) at arc length s; +-infinity at a cusp.
  double curvature(double s) const override;
  std::unique_ptr<PlanarPath> clone() const override { return std::make_unique<BezierPath>(*this); }

  /// Largest |curvature| along the curve, 1/m: sampled on the arc-length table and refined around the
  /// largest sample. Infinite if the curve has a cusp (the mannequin would have to turn on the spot);
  /// the planner rejects paths above the mannequin's limit.
  double maxCurvature() const { return maxCurvature_; }
  const std::array<Vec2, 4>& controlPoints() const { return p_; }
  /// Bezier parameter u in [0, 1] at arc length s.
  double parameterAt(double s) const;
  /// Position and first two derivatives with respect to u.
  Vec2 point(double u) const;
  Vec2 derivative(double u) const;
  Vec2 secondDerivative(double u) const;

private:
  double curvatureAtParameter(double u) const;
  std::vector<double> speedExtrema() const;
  void addInterval(double u0, double u1, double whole, double tol, int depth);
  double polygonLength() const;
  double lengthBetween(double u0, double u1) const;

  std::array<Vec2, 4> p_;
  Vec2 d0_, d1_, d2_;        // B'(u) = d0 + d1 u + d2 u^2 (the hodograph in power form)
  double polygon_ = 0;       // the control polygon's length
  std::vector<double> knots_;       // Bezier parameters of the arc-length table, 0 to 1
  std::vector<double> cumulative_;  // arc length at each knot
  double maxCurvature_ = 0;
};

/// The Bezier local path from a to b. handle: the user distance d from the end points to the middle
/// control points, metres, > 0. Throws porter::Error on a bad handle or a non-finite configuration.
BezierPath bezierSteer(const PlanarConfig& a, const PlanarConfig& b, double handle);

/// Steering object for a mannequin with a fixed handle distance.
class BezierSteering final : public PlanarSteering {
public:
  /// handle: the user distance d of §5.1, metres, > 0.
  explicit BezierSteering(double handle);
  std::unique_ptr<PlanarPath> steer(const PlanarConfig& from, const PlanarConfig& to) const override;
  double handle() const { return handle_; }

private:
  double handle_;
};

}  // namespace porter::planner
