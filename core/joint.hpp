#pragma once
// Joint kinds and their configuration-space operations.
//
// Coordinates (q) and velocities (v) per kind:
//   FreeFlyer  nq 7 (x y z qx qy qz qw), nv 6 (linear, angular; both in the world frame)
//   Planar     nq 3 (x y theta),          nv 3
//   Revolute   nq 1 (angle about axis),   nv 1
//   Prismatic  nq 1 (offset along axis),  nv 1
//   Spherical  nq 3 (Euler angles: R = Rz(a2) Ry(a1) Rx(a0) about the joint frame), nv 3
// The spherical joint is parameterised by Euler angles because anatomical limits are per-axis ranges and the
// analytic arm IK (Tolani et al. 2000) produces angles; the limits keep it away from the Ry = ±90° singularity.
#include <string>

#include "core/math.hpp"

namespace porter {

enum class JointType { FreeFlyer, Planar, Revolute, Prismatic, Spherical };

/// Behaviour groups of §4.2 (Fig. 3).
enum class DofGroup { Locomotion, Grasp, Adaptability };

const char* jointTypeName(JointType t);
JointType jointTypeFromName(const std::string& name);  ///< throws porter::Error on an unknown name
const char* dofGroupName(DofGroup g);
DofGroup dofGroupFromName(const std::string& name);    ///< throws porter::Error on an unknown name

int jointNq(JointType t);
int jointNv(JointType t);

struct Joint {
  std::string name;
  JointType type = JointType::Revolute;
  int parent = -1;                       ///< parent body index, -1 for the world
  Pose placement = Pose::Identity();     ///< joint frame in the parent body frame at q = neutral
  Vec3 axis = Vec3::UnitZ();             ///< Revolute, Prismatic: unit axis in the joint frame
  DofGroup group = DofGroup::Locomotion;
  int idxQ = 0, nq = 0, idxV = 0, nv = 0;
  /// Limits, size nq. FreeFlyer: only the three position coordinates are bounded (the quaternion part is
  /// ignored). Planar: x, y bounded, theta wraps. Revolute with lower = -inf wraps.
  VecX lower, upper;

  /// Transform from the joint frame to the child frame for coordinates qj (size nq).
  Pose motion(const Eigen::Ref<const VecX>& qj) const;
  /// Neutral coordinates (zero angles, identity rotation, clamped into limits).
  VecX neutral() const;
  /// qj ⊕ vj: move along velocity vj (size nv) for unit time.
  VecX integrate(const Eigen::Ref<const VecX>& qj, const Eigen::Ref<const VecX>& vj) const;
  /// Velocity vj such that integrate(q0, vj) = q1.
  VecX difference(const Eigen::Ref<const VecX>& q0, const Eigen::Ref<const VecX>& q1) const;
  /// Configuration at fraction t in [0, 1] on the joint's geodesic from q0 to q1.
  VecX interpolate(const Eigen::Ref<const VecX>& q0, const Eigen::Ref<const VecX>& q1, double t) const;
  /// Distance: metres for translations, radians for rotations, summed.
  double distance(const Eigen::Ref<const VecX>& q0, const Eigen::Ref<const VecX>& q1) const;
  /// Uniform sample within limits (rotations of a free-flyer uniform on SO(3)).
  VecX sample(Rng& rng) const;
  /// True when qj lies within limits (tolerance eps).
  bool withinLimits(const Eigen::Ref<const VecX>& qj, double eps = 1e-9) const;
  /// qj with every bounded coordinate clamped into its limits and angles wrapped where they wrap.
  VecX clamp(const Eigen::Ref<const VecX>& qj) const;
};

}  // namespace porter
