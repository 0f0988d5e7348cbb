#include "core/kinematics.hpp"

#include <cassert>

namespace porter {

void forwardKinematics(const Model& model, Data& data, const VecX& q, const Pose& base) {
  assert(q.size() == model.nq());
  const auto& joints = model.joints();
  for (int k = 0; k < model.numJoints(); ++k) {
    const Joint& j = joints[k];
    const Pose& parent = j.parent < 0 ? base : data.bodyPoses[j.parent];
    data.jointFrames[k] = parent * j.placement;
    data.bodyPoses[k] = data.jointFrames[k] * j.motion(q.segment(j.idxQ, j.nq));
  }
}

void forwardKinematics(const Model& model, Data& data, const VecX& q, const std::vector<int>& joints,
                       const Pose& base) {
  assert(q.size() == model.nq());
  for (int k : joints) {
    const Joint& j = model.joint(k);
    const Pose& parent = j.parent < 0 ? base : data.bodyPoses[j.parent];
    data.jointFrames[k] = parent * j.placement;
    data.bodyPoses[k] = data.jointFrames[k] * j.motion(q.segment(j.idxQ, j.nq));
  }
}

Pose framePose(const Model& model, const Data& data, int frame) {
  const Frame& f = model.frames().at(frame);
  return data.bodyPoses[f.body] * f.placement;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian(const Model& model, const Data& data, const VecX& q, int body,
                                                  const Vec3& pointInBody) {
  Eigen::Matrix<double, 6, Eigen::Dynamic> J = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, model.nv());
  const Vec3 p = data.bodyPoses[body] * pointInBody;
  for (int k : model.chainTo(body)) {
    const Joint& j = model.joint(k);
    const Pose& F = data.jointFrames[k];
    const Mat3 R = F.linear();
    const Vec3 o = F.translation();
    auto col = [&](int c, const Vec3& lin, const Vec3& ang) {
      J.block<3, 1>(0, j.idxV + c) = lin;
      J.block<3, 1>(3, j.idxV + c) = ang;
    };
    auto revolute = [&](int c, const Vec3& axisWorld, const Vec3& origin) {
      col(c, axisWorld.cross(p - origin), axisWorld);
    };
    switch (j.type) {
      case JointType::FreeFlyer: {
        // v = (linear velocity of the root origin, angular velocity), both in the joint's parent frame
        // (the world when the base pose is the identity).
        const Vec3 root = data.bodyPoses[k].translation();
        for (int c = 0; c < 3; ++c) col(c, R.col(c), Vec3::Zero());
        for (int c = 0; c < 3; ++c) revolute(3 + c, R.col(c), root);
        break;
      }
      case JointType::Planar: {
        col(0, R.col(0), Vec3::Zero());
        col(1, R.col(1), Vec3::Zero());
        revolute(2, R.col(2), data.bodyPoses[k].translation());
        break;
      }
      case JointType::Revolute: revolute(0, R * j.axis, o); break;
      case JointType::Prismatic: col(0, R * j.axis, Vec3::Zero()); break;
      case JointType::Spherical: {
        // R = Rz(a2) Ry(a1) Rx(a0): the axes of the three angles in the world frame.
        const double a1 = q[j.idxQ + 1], a2 = q[j.idxQ + 2];
        const Mat3 Rz = Eigen::AngleAxisd(a2, Vec3::UnitZ()).toRotationMatrix();
        const Mat3 Ry = Eigen::AngleAxisd(a1, Vec3::UnitY()).toRotationMatrix();
        revolute(2, R * Vec3::UnitZ(), o);
        revolute(1, R * Rz * Vec3::UnitY(), o);
        revolute(0, R * Rz * Ry * Vec3::UnitX(), o);
        break;
      }
    }
  }
  return J;
}

}  // namespace porter
