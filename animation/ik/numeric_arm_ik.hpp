#pragma once
// Numerical IK for arms the analytic solvers don't fit (a URDF arm that isn't of the UR family): damped least
// squares on the Jacobian of core/kinematics (Wampler 1986; Buss 2004), restarted from random configurations
// within the limits when it stalls. Same call as RobotArmIK::solve.
#include <vector>

#include "animation/ik/ik_result.hpp"
#include "core/character.hpp"

namespace porter::animation {

namespace magic {
/// Damping of the least-squares step (metres): large enough to stay stable near singularities.
constexpr double kDlsDamping = 0.05;
/// Iterations per start, and starts (the given configuration first, then random ones).
constexpr int kDlsIterations = 200;
constexpr int kDlsStarts = 16;
/// Converged when the position error is below this (metres) and the rotation error below it (radians).
constexpr double kDlsTolerance = 1e-7;
/// Largest joint change of one step (radians or metres), so the linearisation holds.
constexpr double kDlsMaxStep = 0.3;
}  // namespace magic

class NumericArmIK {
public:
  /// arm.joints: revolute or prismatic joints in a chain, the effector frame on the last one's body.
  NumericArmIK(const Model& model, const Arm& arm);

  /// Moves the arm's joints of q (size model.nq(); the base and everything else kept) so that the effector
  /// frame reaches `target` (world), the root placed at baseForFK. On failure q is unchanged. The solution
  /// nearest opt.previous (or q's arm angles) among the converged starts is kept.
  IkResult solve(const Model& model, VecX& q, const Pose& baseForFK, const Pose& target,
                 const IkOptions& opt = {}) const;

private:
  std::vector<int> joints_;
  int effector_ = -1;
};

}  // namespace porter::animation
