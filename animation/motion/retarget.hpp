#pragma once
// Motions between skeletons and the mannequin.
//
// 1. The BVH skeleton of a Porter model (ModelSkeleton): one BVH joint per model joint, with the model's joint
//    positions at a reference configuration as its rest pose, so that the built-in motion library (gait_model)
//    can be written as ordinary BVH and read back exactly.
// 2. Retargeting a captured skeleton (the CMU clips) onto the mannequin by a joint map read from a data file
//    (data/motions/cmu_joint_map.json): world rotations are carried over relative to both rest poses, so world
//    bone directions match; then each mannequin joint takes the coordinates nearest that rotation within its
//    limits (Euler angles for spherical joints, the projection on the axis for revolute ones).
#include "animation/motion/bvh.hpp"
#include "core/model.hpp"

#include <string>
#include <vector>

namespace porter::animation {

// ---- Joint coordinates from rotations ----

/// Euler angles (a0, a1, a2) of a spherical joint with R = Rz(a2) Ry(a1) Rx(a0); a1 in [-pi/2, pi/2].
Vec3 sphericalAngles(const Mat3& R);
/// Angle of the rotation's twist about `axis` (unit): the revolute joint nearest to q. In (-pi, pi].
double twistAngle(const Quat& q, const Vec3& axis);
/// Writes into qj (size joint.nq) the coordinates of `joint` whose motion is nearest the rotation `motion`
/// (the joint frame to the child frame), clamped into the joint's limits. Not for free-flyers or planar joints.
void jointCoordinatesFromRotation(const Joint& joint, const Quat& motion, Eigen::Ref<VecX> qj);

// ---- The BVH skeleton of a model ----

/// Skeleton joint k is model joint k (same name; the root keeps six channels, every other joint three
/// rotation channels, revolute joints included). Offsets are the joint positions of `reference` in the world
/// frame, so the skeleton's all-identity pose is the reference configuration.
struct ModelSkeleton {
  Skeleton skeleton;
  VecX reference;                  ///< size model.nq(); its root at the origin, identity rotation
  std::vector<Mat3> restRotation;  ///< per body: world rotation at the reference
};

/// The skeleton of `model` at `reference` (size model.nq(); its root pose is ignored). Leaf bodies get an End
/// Site at each of their model frames (toes, grips, eyes). Throws porter::Error on a size mismatch.
ModelSkeleton modelSkeleton(const Model& model, const VecX& reference);

/// The clip frame of configuration q (size model.nq()). `data` is a working buffer for `model`.
Clip::Frame frameFromConfiguration(const Model& model, Data& data, const ModelSkeleton& sk, const VecX& q);

/// The configuration (size model.nq()) of a frame of a clip whose skeleton has the model's joint names (a clip
/// from frameFromConfiguration, or read back from its BVH file). Joints are matched by name; a model joint
/// absent from the clip keeps its reference coordinates. Angles are clamped into limits.
VecX configurationFromFrame(const Model& model, const ModelSkeleton& sk, const Skeleton& clipSkeleton,
                            const Clip::Frame& frame);

/// A whole clip of configurations; frameTime in seconds.
Clip clipFromConfigurations(const Model& model, const ModelSkeleton& sk, const std::vector<VecX>& qs,
                            double frameTime, std::string name);
/// Every frame of a clip on the model's skeleton, as configurations.
std::vector<VecX> configurationsFromClip(const Model& model, const ModelSkeleton& sk, const Clip& clip);

// ---- Retargeting a captured skeleton onto the mannequin ----

/// One mannequin joint driven by one source joint.
struct JointMapEntry {
  std::string target;      ///< mannequin joint
  std::string source;      ///< source joint whose world rotation drives it
  /// Optional bone ends: the child joint of `target` in the mannequin (a joint or frame name) and of `source`
  /// in the source skeleton. When both are given, the rest bone directions are aligned first, so the world bone
  /// directions match exactly in every frame (before joint limits).
  std::string targetEnd, sourceEnd;
  /// Optional extra rest-pose correction, world frame at rest: R = Rz(yaw) Ry(pitch) Rx(roll), radians.
  Vec3 restCorrectionRpy = Vec3::Zero();
};

struct JointMap {
  std::string name;
  /// Entries for l_hip, r_hip, l_knee and l_ankle are required: the hips place the root, the left leg's
  /// length (hip to knee to ankle) scales it.
  std::vector<JointMapEntry> joints;
};

/// Reads a joint map: {"name": ..., "joints": [{"target": "l_hip", "source": "lfemur", "target_end": "l_knee", "source_end": "ltibia",
/// "rest_correction_deg": [roll, pitch, yaw]}, ...]}. Throws porter::Error with the file and JSON path.
JointMap loadJointMap(const std::string& path);

struct RetargetOptions {
  /// Root translation scale (mannequin metres per source metre); 0: the ratio of the leg lengths (hip to knee
  /// to ankle) of the mannequin and the source.
  double rootScale = 0;
  /// Shift the root vertically so that the lowest heel or toe of the whole clip touches the floor (z = 0).
  bool groundFeet = true;
};

struct RetargetResult {
  std::vector<VecX> frames;  ///< per source frame, a mannequin configuration (size model.nq())
  double frameTime = 0;      ///< seconds, as the source
  double rootScale = 0;      ///< the scale used
  double groundShift = 0;    ///< metres added to the root height by groundFeet
  std::vector<std::string> unmapped;  ///< mannequin joints the map does not drive (they stay at the reference)
};

/// Retargets `source` onto `model` (a mannequin). Both rest poses are taken to be the same posture: the
/// source's all-identity BVH rest and `reference` (size model.nq(); the mannequin's neutral, limbs hanging,
/// matches the usual capture rest with the arms down). Throws porter::Error if a mapped joint is missing.
RetargetResult retarget(const Model& model, const VecX& reference, const Clip& source, const JointMap& map,
                        const RetargetOptions& opt = {});

}  // namespace porter::animation
