#pragma once
// Joint speeds and accelerations of an animation (issue 15, "no pops"): per behaviour chain (§4.2: locomotion,
// grasp, adaptability), the largest angular speed and acceleration of its joints, by finite differences of the
// joint values at the animation's frame rate. A revolute joint's speed is its wrapped angle step times the frame
// rate; a spherical joint's is the angle of its relative rotation from one frame to the next (the Euler
// coordinates' own differences would depend on the axis order), and its acceleration the change of that
// rotation vector. Roots, planar bases and prismatic joints are not angles and are left out.
#include <array>
#include <string>
#include <vector>

#include "animation/animation.hpp"

namespace porter::animation {

namespace magic {
/// rad/s: a pop is a joint turning faster than this, about 570 deg/s. Walking's fastest joint is the knee in
/// early swing, about 7 rad/s (400 deg/s) at natural cadence (Winter, The Biomechanics and Motor Control of
/// Human Gait, 1991); carrying walks no faster. A one-frame jump of 0.5 rad turns at 12.5 rad/s at 25 fps.
constexpr double kPopSpeed = 10.0;
}  // namespace magic

/// The fastest joint of one chain: where its speed and where its acceleration peak.
struct ChainPeak {
  double maxSpeed = 0;         ///< rad/s
  int speedJoint = -1;         ///< model joint index (-1: the chain has no angular joint)
  int speedFrame = -1;         ///< the frame the step ends on (k: from k-1 to k)
  double maxAcceleration = 0;  ///< rad/s^2
  int accelerationJoint = -1, accelerationFrame = -1;  ///< the frame between the two steps (k: k-1, k, k+1)
};

/// Per chain, indexed by DofGroup (Locomotion, Grasp, Adaptability).
using JointMotion = std::array<ChainPeak, 3>;

/// Peaks of a character's joints over `frames` (configurations of `model`) at `fps` frames per second. Throws
/// porter::Error if fps is not positive or a frame's size is not model.nq().
JointMotion measureJointMotion(const Model& model, const std::vector<VecX>& frames, double fps);

/// The same for every character of a scene's animation, in scene order.
std::vector<JointMotion> measureJointMotion(const Scene& scene, const Animation& anim);

}  // namespace porter::animation
