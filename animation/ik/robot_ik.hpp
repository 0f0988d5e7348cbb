#pragma once
// The IK of a robot's arm: the analytic 6R solver (robot_arm_ik.hpp, §3.2.1) when the arm's geometry is of the
// family it solves, the numerical one (numeric_arm_ik.hpp) otherwise — a URDF arm with an offset wrist, say.
// Which one is decided once, from the arm's kinematic parameters, when the solver is made.
#include <memory>
#include <string>

#include "animation/ik/numeric_arm_ik.hpp"
#include "animation/ik/robot_arm_ik.hpp"

namespace porter::animation {

class RobotIK {
public:
  /// Throws porter::Error only when neither solver takes the arm (a joint that is neither revolute nor
  /// prismatic, no effector frame).
  RobotIK(const Model& model, const Arm& arm);

  /// True when the analytic 6R solver fits the arm; `why` (optional) receives why not.
  static bool fitsAnalytic(const Model& model, const Arm& arm, std::string* why = nullptr);

  bool analytic() const { return analytic_ != nullptr; }
  /// Why the numerical IK is used (empty for the analytic one).
  const std::string& whyNumeric() const { return whyNumeric_; }
  /// The analytic solver, or nullptr for a numerical arm.
  const RobotArmIK* analyticSolver() const { return analytic_.get(); }

  /// As RobotArmIK::solve: the arm's angles of q reach `target` (world) with the root at baseForFK; on failure
  /// q is unchanged.
  IkResult solve(const Model& model, VecX& q, const Pose& baseForFK, const Pose& target,
                 const IkOptions& opt = {}) const;

private:
  std::unique_ptr<RobotArmIK> analytic_;
  std::unique_ptr<NumericArmIK> numeric_;
  std::string whyNumeric_;
};

}  // namespace porter::animation
