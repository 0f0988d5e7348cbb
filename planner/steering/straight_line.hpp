#pragma once
// Straight-line steering for the carried object in its own configuration space (paper §5.1): position
// and orientation move linearly from one configuration to the other. A keep-horizontal object has yaw
// only, interpolated along the shorter arc; a free object's rotation is interpolated by slerp.
#include <memory>

#include "core/math.hpp"
#include "planner/steering/local_path.hpp"

namespace porter::planner {

/// The carried object's configuration: position p (metres, world frame) and orientation q (unit).
struct ObjectConfig {
  Vec3 p = Vec3::Zero();
  Quat q = Quat::Identity();
};

/// Rotation angle about +Z of q's heading (the yaw of matrixToRpy), radians in [-pi, pi).
double yawOf(const Quat& q);

/// The configuration a fraction t in [0, 1] of the way from a to b (t is clamped). horizontal: keep the
/// object level, so only yaw is interpolated and the result has zero roll and pitch (any roll or pitch
/// in a or b is dropped); otherwise slerp along the shorter great arc.
ObjectConfig interpolate(const ObjectConfig& a, const ObjectConfig& b, double t, bool horizontal);

/// sqrt(|pa - pb|^2 + (rotationWeight * angle)^2), where angle in [0, pi] is the smallest rotation from
/// a.q to b.q. rotationWeight: metres per radian (e.g. the object's radius), >= 0.
double objectDistance(const ObjectConfig& a, const ObjectConfig& b, double rotationWeight);

/// The object's local path: a straight segment parameterised by t in [0, 1].
struct StraightLinePath {
  ObjectConfig start;
  ObjectConfig goal;
  bool horizontal = false;

  ObjectConfig eval(double t) const { return interpolate(start, goal, t, horizontal); }
  double length(double rotationWeight) const { return objectDistance(start, goal, rotationWeight); }
  /// The same segment from goal to start: reversed().eval(t) == eval(1 - t).
  StraightLinePath reversed() const { return {goal, start, horizontal}; }
};

/// A planar base (a holonomic robot) moving straight from a to b while its heading turns at a constant rate
/// along the shorter arc. Parameterised by a length that counts turning too (radius metres per radian), so a turn
/// on the spot still takes time on the composite path's shared parameter.
class StraightPlanarPath final : public PlanarPath {
public:
  /// radius: metres per radian of heading change in length(), > 0.
  StraightPlanarPath(const PlanarConfig& a, const PlanarConfig& b, double radius);

  double length() const override { return length_; }
  PlanarConfig eval(double s) const override;
  /// Forwards where the motion has a non-negative component along the heading.
  bool forwardAt(double s) const override;
  double curvature(double) const override { return length_ > 0 ? turn_ / length_ : 0; }
  std::unique_ptr<PlanarPath> clone() const override { return std::make_unique<StraightPlanarPath>(*this); }

private:
  PlanarConfig a_{};
  double dx_ = 0, dy_ = 0, turn_ = 0, length_ = 0;
};

/// Steering object for a holonomic base ("straight_line" in the steering registry).
class StraightPlanarSteering final : public PlanarSteering {
public:
  /// radius: metres per radian of heading change counted in a path's length, > 0.
  explicit StraightPlanarSteering(double radius);
  std::unique_ptr<PlanarPath> steer(const PlanarConfig& from, const PlanarConfig& to) const override;

private:
  double radius_;
};

}  // namespace porter::planner
