#include "animation/ik/numeric_arm_ik.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/kinematics.hpp"

namespace porter::animation {

NumericArmIK::NumericArmIK(const Model& model, const Arm& arm) : joints_(arm.joints), effector_(arm.effector) {
  if (joints_.empty()) throw Error("numeric IK: the arm '" + arm.name + "' has no joints");
  if (effector_ < 0 || effector_ >= static_cast<int>(model.frames().size()))
    throw Error("numeric IK: the arm '" + arm.name + "' has no effector frame");
  for (int j : joints_) {
    const JointType t = model.joint(j).type;
    if (t != JointType::Revolute && t != JointType::Prismatic)
      throw Error("numeric IK: joint '" + model.joint(j).name + "' is not revolute or prismatic");
  }
}

IkResult NumericArmIK::solve(const Model& model, VecX& q, const Pose& baseForFK, const Pose& target,
                             const IkOptions& opt) const {
  const int n = static_cast<int>(joints_.size());
  VecX previous(n);
  for (int k = 0; k < n; ++k) previous[k] = q[model.joint(joints_[k]).idxQ];
  if (opt.previous.size() == n) previous = opt.previous;
  const Frame& f = model.frames()[effector_];
  Data data(model);
  Rng rng(0x1C0FFEE);  // the same restarts for the same call
  IkResult best;
  double bestDistance = 1e300;
  VecX bestQ;
  for (int start = 0; start < magic::kDlsStarts; ++start) {
    VecX x = q;
    if (start > 0)
      for (int j : joints_) {
        const Joint& jt = model.joint(j);
        const double lo = std::isfinite(jt.lower[0]) ? jt.lower[0] : -kPi;
        const double hi = std::isfinite(jt.upper[0]) ? jt.upper[0] : kPi;
        x[jt.idxQ] = rng.uniform(lo, hi);
      }
    for (int it = 0; it < magic::kDlsIterations; ++it) {
      forwardKinematics(model, data, x, baseForFK);
      const Pose cur = framePose(model, data, effector_);
      Eigen::Matrix<double, 6, 1> e;
      e.head<3>() = target.translation() - cur.translation();
      const Eigen::AngleAxisd rot(target.linear() * cur.linear().transpose());
      e.tail<3>() = rot.axis() * rot.angle();
      if (e.head<3>().norm() < magic::kDlsTolerance && e.tail<3>().norm() < magic::kDlsTolerance) {
        double d = 0;
        for (int k = 0; k < n; ++k) d += std::abs(x[model.joint(joints_[k]).idxQ] - previous[k]);
        if (d < bestDistance) bestDistance = d, bestQ = x, best.status = IkResult::Ok;
        ++best.solutions;
        break;
      }
      const auto Jfull = jacobian(model, data, x, f.body, f.placement.translation());
      Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, n);
      for (int k = 0; k < n; ++k) J.col(k) = Jfull.col(model.joint(joints_[k]).idxV);
      const double l2 = magic::kDlsDamping * magic::kDlsDamping;
      const Eigen::Matrix<double, 6, 6> A = J * J.transpose() + l2 * Eigen::Matrix<double, 6, 6>::Identity();
      VecX dx = J.transpose() * A.ldlt().solve(e);
      if (dx.cwiseAbs().maxCoeff() > magic::kDlsMaxStep) dx *= magic::kDlsMaxStep / dx.cwiseAbs().maxCoeff();
      for (int k = 0; k < n; ++k) {
        const Joint& jt = model.joint(joints_[k]);
        x[jt.idxQ] = std::clamp(x[jt.idxQ] + dx[k], jt.lower[0], jt.upper[0]);
      }
    }
    if (best.ok() && start == 0) break;  // the nearest start converged: continuity first
  }
  if (best.ok()) q = bestQ;
  return best;
}

}  // namespace porter::animation
