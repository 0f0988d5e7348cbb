#pragma once
// Analytic IK of the robot's 6R arm (§3.2.1: Renaud 2000), for the UR family of geometries: axis 1 not
// parallel to axes 2, 3, 4, which are parallel to each other; axes 5 and 6 intersect (the "wrist point").
// The geometry (axes and points at the zero configuration) is read from the Model, not hard-coded; a model
// that doesn't fit is refused in the constructor.
//
// The derivation, with all rotations products of exponentials about the zero-configuration axes:
//   q1: the wrist point's component along the parallel-axis direction b is unchanged by joints 2–5, so
//       (Rot(w1, q1) b) · P = const: two roots (shoulder left / right);
//   q5: likewise b · (axis 6) depends on q5 only: two roots (wrist up / down);
//   q6: the direction b seen from the tool frame fixes q6 (a plane rotation; free at the wrist singularity);
//   q2, q3, q4: a planar 2R problem for the point on axis 4 (two roots, elbow up / down) and q2+q3+q4 from
//       the orientation. Up to 2 x 2 x 2 = 8 solutions.
#include <vector>

#include "animation/ik/ik_result.hpp"
#include "core/character.hpp"

namespace porter::animation {

class RobotArmIK {
public:
  /// arm.joints: six revolute joints in a chain, effector frame on the last one's body. Throws porter::Error
  /// when the chain doesn't have the UR geometry above (tolerance 1e-9 m, 1e-9 rad).
  RobotArmIK(const Model& model, const Arm& arm);

  /// Solves for the effector frame reaching `target` (world). q (size model.nq()): on input the base (and the
  /// arm angles, the `previous` configuration when opt.previous is empty); on success the 6 arm angles of the
  /// solution nearest `previous` are written, on failure q is unchanged.
  IkResult solve(const Model& model, VecX& q, const Pose& baseForFK, const Pose& target,
                 const IkOptions& opt = {}) const;

  /// Every solution within the joint limits (up to 8, each angle the representative nearest `near`, size 6),
  /// for the target given in the world and the world pose `armBase` of joint 1's frame. Sorted by distance to
  /// `near`. `geometric` (optional) receives how many solutions exist ignoring the limits.
  std::vector<VecX> solveAll(const Pose& armBase, const Pose& target, const VecX& near,
                             int* geometric = nullptr) const;

  /// World pose of joint 1's frame for configuration q (size model.nq()).
  Pose armBase(const Model& model, const VecX& q, const Pose& baseForFK) const;

  /// Joint indices, shoulder first.
  const std::vector<int>& joints() const { return joints_; }

private:
  std::vector<int> joints_;
  std::vector<int> above_;    // joints from the root to joint 1's parent
  std::vector<Joint> chain_;  // the six joints
  Pose effector_;             // effector frame in the last body
  Vec3 w_[6];                 // axes at zero configuration, joint 1 frame
  Vec3 b_;                    // common direction of axes 2, 3, 4 (= w_[1])
  double sign3_ = 1, sign4_ = 1;  // axes 3, 4 relative to b
  Vec3 p2_;                   // a point on axis 2
  Vec3 l2_, l3_;              // axis 2 -> 3 and 3 -> 4 offsets normal to b
  Vec3 wrist0_;               // wrist point (axes 5 ∩ 6) at zero configuration
  Vec3 wristFromAxis4_;       // wrist point minus joint 4's origin, zero configuration
  double wristAlongB_ = 0;    // b · wrist0
  Vec3 wristInEffector_;      // the wrist point in the effector frame
  Vec3 axis6InEffector_;
  Mat3 effectorRot0_;         // effector orientation at zero configuration
};

}  // namespace porter::animation
