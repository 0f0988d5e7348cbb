#pragma once
// Forward kinematics and Jacobians as free functions over (Model, Data).
#include "core/model.hpp"

namespace porter {

/// Fills data.jointFrames and data.bodyPoses for configuration q (size model.nq()), the root placed in `base`.
void forwardKinematics(const Model& model, Data& data, const VecX& q, const Pose& base = Pose::Identity());

/// The same for the joints in `joints` only (increasing indices, each joint's parent listed before it, as in the
/// union of Model::chainTo lists): their entries of data are written with the same products, the others kept.
void forwardKinematics(const Model& model, Data& data, const VecX& q, const std::vector<int>& joints,
                       const Pose& base = Pose::Identity());

/// World pose of a frame after forwardKinematics.
Pose framePose(const Model& model, const Data& data, int frame);

/// Jacobian (6 x nv, rows: linear velocity then angular velocity, world frame) of the point `pointInBody`
/// fixed on body `body`, after forwardKinematics with the same q. Columns are derivatives with respect to
/// the velocity coordinates of Model::integrate.
Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian(const Model& model, const Data& data, const VecX& q, int body,
                                                  const Vec3& pointInBody = Vec3::Zero());

}  // namespace porter
