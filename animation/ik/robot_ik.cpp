#include "animation/ik/robot_ik.hpp"

#include "core/error.hpp"

namespace porter::animation {

bool RobotIK::fitsAnalytic(const Model& model, const Arm& arm, std::string* why) {
  // The analytic solver's constructor is the one place that knows its geometry: it refuses what it can't solve.
  try {
    RobotArmIK probe(model, arm);
    return true;
  } catch (const Error& e) {
    if (why) *why = e.what();
    return false;
  }
}

RobotIK::RobotIK(const Model& model, const Arm& arm) {
  try {
    analytic_ = std::make_unique<RobotArmIK>(model, arm);
  } catch (const Error& e) {
    whyNumeric_ = e.what();
    numeric_ = std::make_unique<NumericArmIK>(model, arm);
  }
}

IkResult RobotIK::solve(const Model& model, VecX& q, const Pose& baseForFK, const Pose& target,
                        const IkOptions& opt) const {
  return analytic_ ? analytic_->solve(model, q, baseForFK, target, opt)
                   : numeric_->solve(model, q, baseForFK, target, opt);
}

}  // namespace porter::animation
