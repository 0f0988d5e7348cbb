#include "animation/joint_motion.hpp"

#include <cmath>

#include "core/error.hpp"

namespace porter::animation {

namespace {

// Rotation step of joint J from qa to qb, as a rotation vector (rad) in the joint's own frame; a revolute
// joint's along its axis.
Vec3 step(const Joint& J, const VecX& qa, const VecX& qb) {
  if (J.type == JointType::Revolute) return Vec3(wrapAngle(qb[J.idxQ] - qa[J.idxQ]), 0, 0);
  const Mat3 Ra = J.motion(qa.segment(J.idxQ, J.nq)).linear(), Rb = J.motion(qb.segment(J.idxQ, J.nq)).linear();
  return logSO3(Ra.transpose() * Rb);
}

}  // namespace

JointMotion measureJointMotion(const Model& model, const std::vector<VecX>& frames, double fps) {
  if (!(fps > 0) || !std::isfinite(fps)) throw Error("joint motion: the frame rate must be positive");
  for (size_t k = 0; k < frames.size(); ++k)
    if (frames[k].size() != model.nq())
      throw Error("joint motion: frame " + std::to_string(k) + " has " + std::to_string(frames[k].size()) +
                  " coordinates, the model " + std::to_string(model.nq()));
  JointMotion out;
  const int n = int(frames.size());
  for (int j = 0; j < model.numJoints(); ++j) {
    const Joint& J = model.joint(j);
    if (J.type != JointType::Revolute && J.type != JointType::Spherical) continue;
    ChainPeak& peak = out[size_t(J.group)];
    if (peak.speedJoint < 0) peak.speedJoint = peak.accelerationJoint = j;
    Vec3 prev = Vec3::Zero();
    for (int k = 1; k < n; ++k) {
      const Vec3 w = step(J, frames[size_t(k - 1)], frames[size_t(k)]) * fps;
      const double speed = w.norm();
      if (speed > peak.maxSpeed) peak = {speed, j, k, peak.maxAcceleration, peak.accelerationJoint, peak.accelerationFrame};
      if (k > 1) {
        const double acc = (w - prev).norm() * fps;
        if (acc > peak.maxAcceleration) {
          peak.maxAcceleration = acc;
          peak.accelerationJoint = j;
          peak.accelerationFrame = k - 1;
        }
      }
      prev = w;
    }
  }
  return out;
}

std::vector<JointMotion> measureJointMotion(const Scene& scene, const Animation& anim) {
  std::vector<JointMotion> out;
  for (int c = 0; c < anim.numCharacters() && c < int(scene.characters.size()); ++c)
    out.push_back(measureJointMotion(scene.characters[size_t(c)].character->model, anim.characters[size_t(c)], anim.fps));
  return out;
}

}  // namespace porter::animation
