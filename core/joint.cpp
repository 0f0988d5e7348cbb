#include "core/joint.hpp"

#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace porter {

const char* jointTypeName(JointType t) {
  switch (t) {
    case JointType::FreeFlyer: return "freeflyer";
    case JointType::Planar: return "planar";
    case JointType::Revolute: return "revolute";
    case JointType::Prismatic: return "prismatic";
    case JointType::Spherical: return "spherical";
  }
  return "?";
}

JointType jointTypeFromName(const std::string& n) {
  for (JointType t : {JointType::FreeFlyer, JointType::Planar, JointType::Revolute, JointType::Prismatic,
                      JointType::Spherical})
    if (n == jointTypeName(t)) return t;
  throw Error("unknown joint type '" + n + "' (expected freeflyer, planar, revolute, prismatic or spherical)");
}

const char* dofGroupName(DofGroup g) {
  switch (g) {
    case DofGroup::Locomotion: return "locomotion";
    case DofGroup::Grasp: return "grasp";
    case DofGroup::Adaptability: return "adaptability";
  }
  return "?";
}

DofGroup dofGroupFromName(const std::string& n) {
  for (DofGroup g : {DofGroup::Locomotion, DofGroup::Grasp, DofGroup::Adaptability})
    if (n == dofGroupName(g)) return g;
  throw Error("unknown DOF group '" + n + "' (expected locomotion, grasp or adaptability)");
}

int jointNq(JointType t) {
  switch (t) {
    case JointType::FreeFlyer: return 7;
    case JointType::Planar: return 3;
    case JointType::Spherical: return 3;
    default: return 1;
  }
}

int jointNv(JointType t) {
  switch (t) {
    case JointType::FreeFlyer: return 6;
    case JointType::Planar: return 3;
    case JointType::Spherical: return 3;
    default: return 1;
  }
}

namespace {

Mat3 eulerToMatrix(const Eigen::Ref<const VecX>& a) {
  return (Eigen::AngleAxisd(a[2], Vec3::UnitZ()) * Eigen::AngleAxisd(a[1], Vec3::UnitY()) *
          Eigen::AngleAxisd(a[0], Vec3::UnitX()))
      .toRotationMatrix();
}

Quat ffQuat(const Eigen::Ref<const VecX>& q) { return Quat(q[6], q[3], q[4], q[5]).normalized(); }

void setFfQuat(VecX& q, const Quat& r) {
  q[3] = r.x();
  q[4] = r.y();
  q[5] = r.z();
  q[6] = r.w();
}

bool wraps(const Joint& j, int i) {
  // An angle without finite limits wraps around.
  return !std::isfinite(j.lower[i]) || !std::isfinite(j.upper[i]);
}

double finiteOr(double v, double fallback) { return std::isfinite(v) ? v : fallback; }

}  // namespace

Pose Joint::motion(const Eigen::Ref<const VecX>& q) const {
  Pose m = Pose::Identity();
  switch (type) {
    case JointType::FreeFlyer:
      m.translation() = q.head<3>();
      m.linear() = ffQuat(q).toRotationMatrix();
      break;
    case JointType::Planar:
      m.translation() = Vec3(q[0], q[1], 0);
      m.linear() = Eigen::AngleAxisd(q[2], Vec3::UnitZ()).toRotationMatrix();
      break;
    case JointType::Revolute: m.linear() = Eigen::AngleAxisd(q[0], axis).toRotationMatrix(); break;
    case JointType::Prismatic: m.translation() = axis * q[0]; break;
    case JointType::Spherical: m.linear() = eulerToMatrix(q); break;
  }
  return m;
}

VecX Joint::neutral() const {
  VecX q = VecX::Zero(nq);
  if (type == JointType::FreeFlyer) q[6] = 1;
  return clamp(q);
}

VecX Joint::integrate(const Eigen::Ref<const VecX>& q, const Eigen::Ref<const VecX>& v) const {
  VecX r = q;
  switch (type) {
    case JointType::FreeFlyer: {
      r.head<3>() += v.head<3>();
      const Quat dq(expSO3(v.tail<3>()));
      setFfQuat(r, (dq * ffQuat(q)).normalized());
      break;
    }
    case JointType::Planar:
      r += v;
      r[2] = wrapAngle(r[2]);
      break;
    default:
      r += v;
      for (int i = 0; i < nq; ++i)
        if (type != JointType::Prismatic && wraps(*this, i)) r[i] = wrapAngle(r[i]);
  }
  return r;
}

VecX Joint::difference(const Eigen::Ref<const VecX>& q0, const Eigen::Ref<const VecX>& q1) const {
  VecX v(nv);
  switch (type) {
    case JointType::FreeFlyer: {
      v.head<3>() = q1.head<3>() - q0.head<3>();
      v.tail<3>() = logSO3((ffQuat(q1) * ffQuat(q0).conjugate()).toRotationMatrix());
      break;
    }
    case JointType::Planar:
      v = q1 - q0;
      v[2] = wrapAngle(v[2]);
      break;
    default:
      v = q1 - q0;
      for (int i = 0; i < nq; ++i)
        if (type != JointType::Prismatic && wraps(*this, i)) v[i] = wrapAngle(v[i]);
  }
  return v;
}

VecX Joint::interpolate(const Eigen::Ref<const VecX>& q0, const Eigen::Ref<const VecX>& q1, double t) const {
  if (type == JointType::FreeFlyer) {
    VecX r(7);
    r.head<3>() = (1 - t) * q0.head<3>() + t * q1.head<3>();
    setFfQuat(r, ffQuat(q0).slerp(t, ffQuat(q1)));
    return r;
  }
  return integrate(q0, t * difference(q0, q1));
}

double Joint::distance(const Eigen::Ref<const VecX>& q0, const Eigen::Ref<const VecX>& q1) const {
  const VecX d = difference(q0, q1);
  switch (type) {
    case JointType::FreeFlyer: return d.head<3>().norm() + d.tail<3>().norm();
    case JointType::Planar: return d.head<2>().norm() + std::abs(d[2]);
    case JointType::Spherical: return logSO3(eulerToMatrix(q0).transpose() * eulerToMatrix(q1)).norm();
    default: return std::abs(d[0]);
  }
}

VecX Joint::sample(Rng& rng) const {
  VecX q(nq);
  auto range = [&](int i, double lo, double hi) { q[i] = rng.uniform(finiteOr(lower[i], lo), finiteOr(upper[i], hi)); };
  switch (type) {
    case JointType::FreeFlyer:
      for (int i = 0; i < 3; ++i) range(i, -1, 1);
      setFfQuat(q, rng.uniformRotation());
      break;
    case JointType::Planar:
      range(0, -1, 1);
      range(1, -1, 1);
      range(2, -kPi, kPi);
      break;
    case JointType::Prismatic: range(0, -1, 1); break;
    default:
      for (int i = 0; i < nq; ++i) range(i, -kPi, kPi);
  }
  return q;
}

bool Joint::withinLimits(const Eigen::Ref<const VecX>& q, double eps) const {
  const int n = type == JointType::FreeFlyer ? 3 : nq;
  for (int i = 0; i < n; ++i)
    if (q[i] < lower[i] - eps || q[i] > upper[i] + eps) return false;
  return true;
}

VecX Joint::clamp(const Eigen::Ref<const VecX>& q) const {
  VecX r = q;
  if (type == JointType::FreeFlyer) {
    for (int i = 0; i < 3; ++i) r[i] = std::clamp(r[i], lower[i], upper[i]);
    setFfQuat(r, ffQuat(q));
    return r;
  }
  for (int i = 0; i < nq; ++i) {
    const bool angle = type != JointType::Prismatic && !(type == JointType::Planar && i < 2);
    if (angle && wraps(*this, i))
      r[i] = wrapAngle(r[i]);
    else
      r[i] = std::clamp(r[i], lower[i], upper[i]);
  }
  return r;
}

}  // namespace porter
