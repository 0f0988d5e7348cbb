#include "planner/steering/straight_line.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace porter::planner {

double yawOf(const Quat& q) { return wrapAngle(matrixToRpy(q.normalized().toRotationMatrix()).z()); }

ObjectConfig interpolate(const ObjectConfig& a, const ObjectConfig& b, double t, bool horizontal) {
  t = std::clamp(t, 0.0, 1.0);
  ObjectConfig c;
  c.p = (1 - t) * a.p + t * b.p;
  if (horizontal) {
    const double ya = yawOf(a.q), dyaw = wrapAngle(yawOf(b.q) - ya);
    c.q = Quat(Eigen::AngleAxisd(ya + t * dyaw, Vec3::UnitZ()));
  } else {
    // Eigen's slerp flips the sign of one quaternion when their dot product is negative, so it
    // follows the shorter of the two arcs between the rotations.
    c.q = a.q.normalized().slerp(t, b.q.normalized());
  }
  return c;
}

double objectDistance(const ObjectConfig& a, const ObjectConfig& b, double rotationWeight) {
  const double angle = a.q.normalized().angularDistance(b.q.normalized());
  return std::hypot((a.p - b.p).norm(), rotationWeight * angle);
}

StraightPlanarPath::StraightPlanarPath(const PlanarConfig& a, const PlanarConfig& b, double radius)
    : a_(a), dx_(b.x - a.x), dy_(b.y - a.y), turn_(wrapAngle(b.theta - a.theta)) {
  if (!(radius > 0)) throw Error("straight-line steering: the turn radius must be positive");
  if (!std::isfinite(dx_) || !std::isfinite(dy_) || !std::isfinite(turn_))
    throw Error("straight-line steering: a configuration is not finite");
  length_ = std::hypot(dx_, dy_) + radius * std::abs(turn_);
}

PlanarConfig StraightPlanarPath::eval(double s) const {
  const double t = length_ > 0 ? std::clamp(s / length_, 0.0, 1.0) : 0.0;
  return {a_.x + t * dx_, a_.y + t * dy_, wrapAngle(a_.theta + t * turn_)};
}

bool StraightPlanarPath::forwardAt(double s) const {
  const double h = eval(s).theta;
  return std::cos(h) * dx_ + std::sin(h) * dy_ >= 0;
}

StraightPlanarSteering::StraightPlanarSteering(double radius) : radius_(radius) {
  if (!(radius > 0)) throw Error("straight-line steering: the turn radius must be positive");
}

std::unique_ptr<PlanarPath> StraightPlanarSteering::steer(const PlanarConfig& from, const PlanarConfig& to) const {
  return std::make_unique<StraightPlanarPath>(from, to, radius_);
}

}  // namespace porter::planner

