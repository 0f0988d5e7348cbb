#include "planner/steering/straight_line.hpp"

#include <algorithm>
#include <cmath>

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

}  // namespace porter::planner
