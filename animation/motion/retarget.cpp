#include "animation/motion/retarget.hpp"

#include "core/error.hpp"
#include "core/json_reader.hpp"
#include "core/kinematics.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace porter::animation {

namespace {

// The reference with its root at the origin: the skeleton's rest is independent of where the model stands.
VecX rootAtOrigin(const Model& model, VecX q) {
  const Joint& r = model.joint(0);
  if (r.type == JointType::FreeFlyer) {
    q.segment(r.idxQ, 3).setZero();
    q.segment(r.idxQ + 3, 4) << 0, 0, 0, 1;
  } else if (r.type == JointType::Planar) {
    q.segment(r.idxQ, 3).setZero();
  }
  return q;
}

std::vector<int> childrenCount(const Model& model) {
  std::vector<int> n(size_t(model.numBodies()), 0);
  for (const Joint& j : model.joints())
    if (j.parent >= 0) ++n[size_t(j.parent)];
  return n;
}

// Index of each model joint in a clip skeleton, by name (-1 when absent).
std::vector<int> matchByName(const Model& model, const Skeleton& sk) {
  std::vector<int> m(size_t(model.numJoints()), -1);
  for (int k = 0; k < model.numJoints(); ++k) m[size_t(k)] = sk.find(model.joint(k).name);
  return m;
}

void setRoot(const Joint& root, const Vec3& p, const Quat& r, VecX& q) {
  if (root.type == JointType::FreeFlyer) {
    q.segment(root.idxQ, 3) = p;
    const Quat n = r.normalized();
    q.segment(root.idxQ + 3, 4) << n.x(), n.y(), n.z(), n.w();
  } else if (root.type == JointType::Planar) {
    const Vec3 x = r * Vec3::UnitX();
    q.segment(root.idxQ, 3) << p.x(), p.y(), std::atan2(x.y(), x.x());
  }
}

Mat3 motionRotation(const Joint& j, const VecX& q) { return j.motion(q.segment(j.idxQ, j.nq)).linear(); }

}  // namespace

// ---- Joint coordinates from rotations ----

Vec3 sphericalAngles(const Mat3& R) {
  const double a1 = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  const double a0 = std::atan2(R(2, 1), R(2, 2));
  const double a2 = std::atan2(R(1, 0), R(0, 0));
  return {a0, a1, a2};
}

double twistAngle(const Quat& q, const Vec3& axis) {
  // Swing-twist decomposition: the twist keeps the quaternion's component along the axis.
  const double s = q.vec().dot(axis);
  double a = 2 * std::atan2(s, q.w());
  if (a > kPi) a -= 2 * kPi;
  if (a <= -kPi) a += 2 * kPi;
  return a;
}

void jointCoordinatesFromRotation(const Joint& joint, const Quat& motion, Eigen::Ref<VecX> qj) {
  switch (joint.type) {
    case JointType::Spherical: qj = sphericalAngles(motion.toRotationMatrix()); break;
    case JointType::Revolute: qj[0] = twistAngle(motion, joint.axis); break;
    case JointType::Prismatic: qj[0] = 0; break;
    default: throw Error("jointCoordinatesFromRotation: joint '" + joint.name + "' is not a rotation joint");
  }
  for (int i = 0; i < joint.nq; ++i)
    if (std::isfinite(joint.lower[i]) && std::isfinite(joint.upper[i]))
      qj[i] = std::clamp(qj[i], joint.lower[i], joint.upper[i]);
}

// ---- The BVH skeleton of a model ----

ModelSkeleton modelSkeleton(const Model& model, const VecX& reference) {
  if (reference.size() != model.nq())
    throw Error("modelSkeleton: the reference has " + std::to_string(reference.size()) + " coordinates, the model " +
                std::to_string(model.nq()));
  ModelSkeleton out;
  out.reference = rootAtOrigin(model, reference);
  Data data(model);
  forwardKinematics(model, data, out.reference);
  const std::vector<int> children = childrenCount(model);
  for (int k = 0; k < model.numJoints(); ++k) {
    const Joint& j = model.joint(k);
    Skeleton::Joint sj;
    sj.name = j.name;
    sj.parent = j.parent;
    if (j.parent >= 0) sj.offset = data.jointFrames[size_t(k)].translation() - data.bodyPoses[size_t(j.parent)].translation();
    if (k == 0)
      sj.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition,
                     Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
    else
      sj.channels = {Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
    if (children[size_t(k)] == 0) {
      // One End Site, at the body's farthest frame (the toe, the grip, the eyes): most BVH readers take one.
      double best = -1;
      Vec3 site = Vec3::Zero();
      for (const Frame& f : model.frames()) {
        if (f.body != k) continue;
        const Vec3 d = data.bodyPoses[size_t(k)].linear() * f.placement.translation();
        if (d.norm() > best) {
          best = d.norm();
          site = d;
        }
      }
      if (best >= 0) sj.endSites.push_back(site);
    }
    out.skeleton.joints.push_back(std::move(sj));
    out.restRotation.push_back(data.bodyPoses[size_t(k)].linear());
  }
  return out;
}

Clip::Frame frameFromConfiguration(const Model& model, Data& data, const ModelSkeleton& sk, const VecX& q) {
  forwardKinematics(model, data, q);
  const size_t n = size_t(model.numJoints());
  Clip::Frame f;
  f.translations.resize(n);
  f.rotations.resize(n);
  std::vector<Mat3> world(n);
  for (size_t k = 0; k < n; ++k) {
    // The skeleton's world rotation is the body's rotation relative to its rest.
    world[k] = data.bodyPoses[k].linear() * sk.restRotation[k].transpose();
    const int p = sk.skeleton.joints[k].parent;
    f.rotations[k] = Quat(p < 0 ? world[k] : Mat3(world[size_t(p)].transpose() * world[k])).normalized();
    f.translations[k] = p < 0 ? Vec3(data.bodyPoses[k].translation()) : sk.skeleton.joints[k].offset;
  }
  return f;
}

namespace {

VecX configurationFromMatched(const Model& model, const ModelSkeleton& sk, const Skeleton& clipSkeleton,
                              const std::vector<int>& match, const Clip::Frame& frame) {
  const std::vector<Pose> w = forwardKinematics(clipSkeleton, frame);
  VecX q = sk.reference;
  std::vector<Mat3> achieved(size_t(model.numJoints()));
  for (int k = 0; k < model.numJoints(); ++k) {
    const Joint& j = model.joint(k);
    const int c = match[size_t(k)];
    if (j.parent < 0) {
      if (c >= 0) setRoot(j, w[size_t(c)].translation(), Quat(w[size_t(c)].linear() * sk.restRotation[size_t(k)]), q);
      achieved[size_t(k)] = j.placement.linear() * motionRotation(j, q);
      continue;
    }
    const Mat3 frameRot = achieved[size_t(j.parent)] * j.placement.linear();
    if (c >= 0 && j.nq > 0 && j.type != JointType::Planar && j.type != JointType::FreeFlyer) {
      // Target body rotation from the clip; the joint's motion relative to what its parent actually reached.
      const Mat3 target = w[size_t(c)].linear() * sk.restRotation[size_t(k)];
      jointCoordinatesFromRotation(j, Quat(frameRot.transpose() * target), q.segment(j.idxQ, j.nq));
    }
    achieved[size_t(k)] = frameRot * motionRotation(j, q);
  }
  return q;
}

}  // namespace

VecX configurationFromFrame(const Model& model, const ModelSkeleton& sk, const Skeleton& clipSkeleton,
                            const Clip::Frame& frame) {
  return configurationFromMatched(model, sk, clipSkeleton, matchByName(model, clipSkeleton), frame);
}

Clip clipFromConfigurations(const Model& model, const ModelSkeleton& sk, const std::vector<VecX>& qs,
                            double frameTime, std::string name) {
  if (!(frameTime > 0)) throw Error("clipFromConfigurations: the frame time must be positive");
  Clip clip;
  clip.name = std::move(name);
  clip.skeleton = sk.skeleton;
  clip.frameTime = frameTime;
  Data data(model);
  clip.frames.reserve(qs.size());
  for (const VecX& q : qs) {
    if (q.size() != model.nq()) throw Error("clipFromConfigurations: a configuration has the wrong size");
    clip.frames.push_back(frameFromConfiguration(model, data, sk, q));
  }
  return clip;
}

std::vector<VecX> configurationsFromClip(const Model& model, const ModelSkeleton& sk, const Clip& clip) {
  const std::vector<int> match = matchByName(model, clip.skeleton);
  std::vector<VecX> out;
  out.reserve(clip.frames.size());
  for (const Clip::Frame& f : clip.frames) out.push_back(configurationFromMatched(model, sk, clip.skeleton, match, f));
  return out;
}

// ---- Retargeting ----

JointMap loadJointMap(const std::string& path) {
  const nlohmann::json doc = JsonNode::parseFile(path);
  const JsonNode root(doc, path);
  root.requireObject();
  JointMap map;
  map.name = root.string("name", "");
  const JsonNode joints = root["joints"];
  joints.requireArray();
  for (size_t i = 0; i < joints.size(); ++i) {
    const JsonNode e = joints[i];
    e.requireObject();
    JointMapEntry m;
    m.target = e["target"].string();
    m.source = e["source"].string();
    m.targetEnd = e.string("target_end", "");
    m.sourceEnd = e.string("source_end", "");
    if (m.targetEnd.empty() != m.sourceEnd.empty())
      e.fail("both \"target_end\" and \"source_end\", or neither");
    if (e.has("rest_correction_deg")) m.restCorrectionRpy = e["rest_correction_deg"].vec3() * (kPi / 180);
    map.joints.push_back(std::move(m));
  }
  for (const char* need : {"l_hip", "r_hip", "l_knee", "l_ankle"})
    if (std::none_of(map.joints.begin(), map.joints.end(), [&](const JointMapEntry& m) { return m.target == need; }))
      joints.fail(std::string("an entry whose target is \"") + need + "\"");
  return map;
}

RetargetResult retarget(const Model& model, const VecX& reference, const Clip& source, const JointMap& map,
                        const RetargetOptions& opt) {
  const std::string who = "retarget " + source.name;
  if (reference.size() != model.nq()) throw Error(who + ": the reference has the wrong size");
  if (model.joint(0).type != JointType::FreeFlyer) throw Error(who + ": the target's root must be a free-flyer");
  const Skeleton& src = source.skeleton;

  // Rest poses: the source's all-identity pose and the mannequin's reference.
  Clip::Frame srcRest;
  for (const auto& j : src.joints) {
    srcRest.translations.push_back(j.offset);
    srcRest.rotations.push_back(Quat::Identity());
  }
  const std::vector<Pose> srcRestWorld = forwardKinematics(src, srcRest);
  const VecX ref = rootAtOrigin(model, reference);
  Data data(model);
  forwardKinematics(model, data, ref);
  auto modelPoint = [&](const std::string& name) -> Vec3 {
    if (const int j = model.jointIndex(name); j >= 0) return data.jointFrames[size_t(j)].translation();
    if (const int f = model.frameIndex(name); f >= 0) return framePose(model, data, f).translation();
    throw Error(who + ": the mannequin has no joint or frame named '" + name + "'");
  };
  auto sourceJoint = [&](const std::string& name) {
    const int j = src.find(name);
    if (j < 0) throw Error(who + ": the source has no joint named '" + name + "' (joint map " + map.name + ")");
    return j;
  };

  // Per mannequin joint: the driving source joint and the constant C with R_target(t) = S(t) C.
  const size_t nj = size_t(model.numJoints());
  std::vector<int> driver(nj, -1);
  std::vector<Mat3> C(nj, Mat3::Identity());
  int srcHip[2] = {-1, -1}, srcKnee = -1, srcAnkle = -1;
  for (const JointMapEntry& m : map.joints) {
    const int k = model.jointIndex(m.target);
    if (k < 0) throw Error(who + ": the mannequin has no joint named '" + m.target + "'");
    const int s = sourceJoint(m.source);
    driver[size_t(k)] = s;
    Mat3 align = Mat3::Identity();
    if (!m.targetEnd.empty()) {
      const Vec3 dm = (modelPoint(m.targetEnd) - data.jointFrames[size_t(k)].translation()).normalized();
      const Vec3 ds = (srcRestWorld[size_t(sourceJoint(m.sourceEnd))].translation() - srcRestWorld[size_t(s)].translation())
                          .normalized();
      align = Quat::FromTwoVectors(dm, ds).toRotationMatrix();
    }
    const Mat3 corr = rpyToMatrix(m.restCorrectionRpy[0], m.restCorrectionRpy[1], m.restCorrectionRpy[2]);
    C[size_t(k)] = corr * align * data.bodyPoses[size_t(k)].linear();
    if (m.target == "l_hip") srcHip[0] = s;
    if (m.target == "r_hip") srcHip[1] = s;
    if (m.target == "l_knee") srcKnee = s;
    if (m.target == "l_ankle") srcAnkle = s;
  }
  if (srcHip[0] < 0 || srcHip[1] < 0 || srcKnee < 0 || srcAnkle < 0)
    throw Error(who + ": the joint map must drive l_hip, r_hip, l_knee and l_ankle");

  RetargetResult out;
  out.frameTime = source.frameTime;
  for (size_t k = 0; k < nj; ++k)
    if (driver[k] < 0 && k > 0) out.unmapped.push_back(model.joint(int(k)).name);

  // Root scale: leg length ratio (hip to knee to ankle at rest).
  const int lh = model.jointIndex("l_hip"), lk = model.jointIndex("l_knee"), la = model.jointIndex("l_ankle");
  const double legModel = (data.jointFrames[size_t(lk)].translation() - data.jointFrames[size_t(lh)].translation()).norm() +
                          (data.jointFrames[size_t(la)].translation() - data.jointFrames[size_t(lk)].translation()).norm();
  const double legSource = (srcRestWorld[size_t(srcKnee)].translation() - srcRestWorld[size_t(srcHip[0])].translation()).norm() +
                           (srcRestWorld[size_t(srcAnkle)].translation() - srcRestWorld[size_t(srcKnee)].translation()).norm();
  if (!(legSource > 1e-6)) throw Error(who + ": the source leg has no length");
  out.rootScale = opt.rootScale > 0 ? opt.rootScale : legModel / legSource;
  // The mannequin's hip centre in its pelvis frame: the root is placed so that the hip centres coincide.
  const int rh = model.jointIndex("r_hip");
  const Vec3 hipCentreModel =
      0.5 * (data.jointFrames[size_t(lh)].translation() + data.jointFrames[size_t(rh)].translation()) -
      data.bodyPoses[0].translation();

  const Joint& root = model.joint(0);
  std::vector<Mat3> achieved(nj);
  out.frames.reserve(source.frames.size());
  for (const Clip::Frame& f : source.frames) {
    const std::vector<Pose> w = forwardKinematics(src, f);
    VecX q = ref;
    const Mat3 rootRot = driver[0] >= 0 ? Mat3(w[size_t(driver[0])].linear() * C[0]) : Mat3::Identity();
    const Vec3 hipSrc = 0.5 * (w[size_t(srcHip[0])].translation() + w[size_t(srcHip[1])].translation());
    setRoot(root, out.rootScale * hipSrc - rootRot * hipCentreModel, Quat(rootRot), q);
    achieved[0] = root.placement.linear() * motionRotation(root, q);
    for (size_t k = 1; k < nj; ++k) {
      const Joint& j = model.joint(int(k));
      const Mat3 frameRot = achieved[size_t(j.parent)] * j.placement.linear();
      if (driver[k] >= 0 && (j.type == JointType::Spherical || j.type == JointType::Revolute)) {
        const Mat3 target = w[size_t(driver[k])].linear() * C[k];
        jointCoordinatesFromRotation(j, Quat(frameRot.transpose() * target), q.segment(j.idxQ, j.nq));
      }
      achieved[k] = frameRot * motionRotation(j, q);
    }
    out.frames.push_back(std::move(q));
  }

  if (opt.groundFeet && !out.frames.empty()) {
    std::vector<int> feet;
    for (const char* n : {"l_heel", "l_toe", "r_heel", "r_toe"})
      if (const int fi = model.frameIndex(n); fi >= 0) feet.push_back(fi);
    if (!feet.empty()) {
      double lowest = std::numeric_limits<double>::infinity();
      for (const VecX& q : out.frames) {
        forwardKinematics(model, data, q);
        for (int fi : feet) lowest = std::min(lowest, framePose(model, data, fi).translation().z());
      }
      out.groundShift = -lowest;
      for (VecX& q : out.frames) q[root.idxQ + 2] += out.groundShift;
    }
  }
  return out;
}

}  // namespace porter::animation
