#include "animation/ik/robot_arm_ik.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "animation/ik/ik_math.hpp"
#include "core/error.hpp"

namespace porter::animation {

namespace {

constexpr double kGeomTol = 1e-9;     // m and rad: "parallel" and "intersecting" when checking the model
constexpr double kLimitTol = 1e-10;   // rad: slack on a joint limit
constexpr double kVerifyTol = 1e-7;   // m and rad: closing FK check of every solution
constexpr double kSameSolution = 1e-9;  // rad: two solutions this close are one (double roots)

using ikmath::angleWithin;
using ikmath::rotationAbout;
using ikmath::solveTrig;

Mat3 rot(const Vec3& axis, double a) { return Eigen::AngleAxisd(a, axis).toRotationMatrix(); }

}  // namespace

RobotArmIK::RobotArmIK(const Model& model, const Arm& arm) {
  auto refuse = [&](const std::string& why) {
    throw Error("RobotArmIK: arm '" + arm.name + "' of model '" + model.name() + "': " + why);
  };
  if (arm.joints.size() != 6) refuse("needs 6 joints, has " + std::to_string(arm.joints.size()));
  joints_ = arm.joints;
  for (int k = 0; k < 6; ++k) {
    const Joint& j = model.joint(joints_[k]);
    if (j.type != JointType::Revolute) refuse("joint '" + j.name + "' is not revolute");
    if (k > 0 && j.parent != joints_[k - 1]) refuse("joints are not a chain");
    chain_.push_back(j);
    chain_.back().axis = j.axis.normalized();
  }
  if (arm.effector < 0 || arm.effector >= static_cast<int>(model.frames().size()) ||
      model.frames()[arm.effector].body != joints_[5])
    refuse("effector frame is not on the last joint's body");
  effector_ = model.frames()[arm.effector].placement;
  above_ = model.chainTo(joints_[0]);
  above_.pop_back();

  // Axes and points at the zero configuration, in joint 1's frame.
  Pose T = Pose::Identity();
  Vec3 p[6];
  for (int k = 0; k < 6; ++k) {
    if (k > 0) T = T * chain_[k].placement;
    w_[k] = T.linear() * chain_[k].axis;
    p[k] = T.translation();
  }
  const Pose M = T * effector_;
  b_ = w_[1];
  for (int k : {2, 3}) {
    if (w_[k].cross(b_).norm() > kGeomTol) refuse("axes 2, 3 and 4 are not parallel");
  }
  sign3_ = w_[2].dot(b_) < 0 ? -1 : 1;
  sign4_ = w_[3].dot(b_) < 0 ? -1 : 1;
  if (w_[0].cross(b_).norm() < 1e-6) refuse("axis 1 is parallel to axes 2-4");
  if (w_[4].cross(b_).norm() < 1e-6) refuse("axis 5 is parallel to axes 2-4");
  const Vec3 n56 = w_[4].cross(w_[5]);
  if (n56.norm() < 1e-6) refuse("axes 5 and 6 are parallel");
  if (std::abs((p[5] - p[4]).dot(n56)) / n56.norm() > kGeomTol) refuse("axes 5 and 6 don't intersect");
  // Their intersection: the point of axis 6 nearest axis 5.
  const Vec3 d = p[4] - p[5];
  const double c56 = w_[4].dot(w_[5]);
  const double t6 = (w_[5].dot(d) - c56 * w_[4].dot(d)) / (1 - c56 * c56);
  wrist0_ = p[5] + t6 * w_[5];
  wristFromAxis4_ = wrist0_ - p[3];
  wristAlongB_ = b_.dot(wrist0_);
  wristInEffector_ = M.inverse() * wrist0_;
  axis6InEffector_ = M.linear().transpose() * w_[5];
  effectorRot0_ = M.linear();
  p2_ = p[1];
  auto normal = [&](const Vec3& x) { return Vec3(x - b_.dot(x) * b_); };
  l2_ = normal(p[2] - p[1]);
  l3_ = normal(p[3] - p[2]);
  if (l2_.norm() < 1e-6 || l3_.norm() < 1e-6) refuse("axes 2-3 or 3-4 coincide (no planar 2R sub-chain)");
}

Pose RobotArmIK::armBase(const Model& model, const VecX& q, const Pose& baseForFK) const {
  if (q.size() != model.nq()) throw Error("RobotArmIK: configuration size " + std::to_string(q.size()) +
                                          ", model nq " + std::to_string(model.nq()));
  // Same products, in the same order, as forwardKinematics.
  Pose pose = baseForFK;
  for (int k : above_) {
    const Joint& j = model.joint(k);
    pose = pose * j.placement * j.motion(q.segment(j.idxQ, j.nq));
  }
  return pose * chain_[0].placement;
}

std::vector<VecX> RobotArmIK::solveAll(const Pose& armBase, const Pose& target, const VecX& near,
                                       int* geometric) const {
  if (near.size() != 6) throw Error("RobotArmIK: `near` has " + std::to_string(near.size()) + " angles, expected 6");
  const Pose Tt = armBase.inverse() * target;  // target in joint 1's frame
  const Vec3 P = Tt * wristInEffector_;        // wrist point
  const Vec3 z6 = Tt.linear() * axis6InEffector_;
  const Vec3& w1 = w_[0];
  const Vec3& w5 = w_[4];
  const Vec3& w6 = w_[5];
  const Vec3 w3 = sign3_ * b_;
  std::vector<VecX> raw;
  std::array<double, 2> r1, r5, r3;

  // q1: b(q1) · P = b · wrist0, with b(q1) = Rot(w1, q1) b.
  const Vec3 bn = b_ - w1.dot(b_) * w1, bc = w1.cross(b_);
  const int n1 = solveTrig(bn.dot(P), bc.dot(P), wristAlongB_ - w1.dot(b_) * w1.dot(P), r1);
  for (int i1 = 0; i1 < n1; ++i1) {
    const Mat3 R1 = rot(w1, r1[i1]);
    // q5: b · Rot(w5, q5) w6 = b · (R1^T z6).
    const Vec3 w6n = w6 - w5.dot(w6) * w5;
    const int n5 = solveTrig(b_.dot(w6n), b_.dot(w5.cross(w6)), b_.dot(R1.transpose() * z6) -
                             b_.dot(w5) * w5.dot(w6), r5);
    for (int i5 = 0; i5 < n5; ++i5) {
      const Mat3 R5 = rot(w5, r5[i5]);
      // q6: Rot(w6, -q6) R5^T b = M^T Tt^T R1 b (the direction b seen from the tool).
      double x = 0, q6 = near[5];
      if (rotationAbout(w6, R5.transpose() * b_, effectorRot0_ * Tt.linear().transpose() * R1 * b_, x)) q6 = -x;
      const Mat3 R6 = rot(w6, q6);
      // q2 + q3 + q4 from Rot(b, q234) = R1^T R M^T R6^T R5^T.
      const Mat3 Q = R1.transpose() * Tt.linear() * effectorRot0_.transpose() * R6.transpose() * R5.transpose();
      const Vec3 ref = b_.unitOrthogonal();
      const Vec3 Qr = Q * ref;
      const double q234 = std::atan2(b_.dot(ref.cross(Qr)), ref.dot(Qr));
      // The point of axis 4 (joint 4's zero origin), from the wrist point and link 4's orientation.
      const Vec3 X4 = R1.transpose() * P - rot(b_, q234) * wristFromAxis4_;
      Vec3 D = X4 - p2_;
      D -= b_.dot(D) * b_;
      // q3: |D|^2 = |l2|^2 + |l3|^2 + 2 l2 · Rot(w3, q3) l3.
      const int n3 = solveTrig(l2_.dot(l3_), l2_.dot(w3.cross(l3_)),
                               (D.squaredNorm() - l2_.squaredNorm() - l3_.squaredNorm()) / 2, r3);
      for (int i3 = 0; i3 < n3; ++i3) {
        double q2 = 0;
        if (!rotationAbout(b_, l2_ + rot(w3, r3[i3]) * l3_, D, q2)) q2 = near[1];
        const double q4 = sign4_ * (q234 - q2 - sign3_ * r3[i3]);
        VecX s(6);
        s << r1[i1], q2, r3[i3], wrapAngle(q4), r5[i5], wrapAngle(q6);
        raw.push_back(s);
      }
    }
  }
  if (geometric) *geometric = static_cast<int>(raw.size());

  // Within limits, nearest representatives, checked by the joints' own motions, duplicates dropped.
  std::vector<VecX> out;
  for (const VecX& s : raw) {
    VecX c(6);
    bool ok = true;
    for (int k = 0; k < 6 && ok; ++k)
      ok = angleWithin(s[k], chain_[k].lower[0], chain_[k].upper[0], near[k], kLimitTol, c[k]);
    if (!ok) continue;
    Pose T = Pose::Identity();
    for (int k = 0; k < 6; ++k) T = T * (k > 0 ? chain_[k].placement : Pose::Identity()) * chain_[k].motion(c.segment(k, 1));
    T = T * effector_;
    if ((T.translation() - Tt.translation()).norm() > kVerifyTol ||
        logSO3(T.linear().transpose() * Tt.linear()).norm() > kVerifyTol)
      continue;
    const bool dup = std::any_of(out.begin(), out.end(), [&](const VecX& o) {
      for (int k = 0; k < 6; ++k)
        if (std::abs(wrapAngle(o[k] - c[k])) > kSameSolution) return false;
      return true;
    });
    if (!dup) out.push_back(c);
  }
  std::sort(out.begin(), out.end(),
            [&](const VecX& a, const VecX& b) { return (a - near).squaredNorm() < (b - near).squaredNorm(); });
  return out;
}

IkResult RobotArmIK::solve(const Model& model, VecX& q, const Pose& baseForFK, const Pose& target,
                           const IkOptions& opt) const {
  const Pose base = armBase(model, q, baseForFK);
  if (opt.previous.size() != 0 && opt.previous.size() != 6)
    throw Error("RobotArmIK: IkOptions::previous has " + std::to_string(opt.previous.size()) + " angles, expected 6");
  VecX near(6);
  for (int k = 0; k < 6; ++k) near[k] = q[chain_[k].idxQ];
  if (opt.previous.size() == 6) near = opt.previous;
  int geometric = 0;
  const std::vector<VecX> all = solveAll(base, target, near, &geometric);
  IkResult res;
  res.solutions = static_cast<int>(all.size());
  if (all.empty()) {
    res.status = geometric > 0 ? IkResult::JointLimits : IkResult::OutOfReach;
    return res;
  }
  for (int k = 0; k < 6; ++k) q[chain_[k].idxQ] = all.front()[k];
  res.status = IkResult::Ok;
  return res;
}

}  // namespace porter::animation
