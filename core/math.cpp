#include "core/math.hpp"

#include <algorithm>
#include <cmath>

namespace porter {

double wrapAngle(double a) {
  if (a >= -kPi && a < kPi) return a;  // nearly always: the planners' inner loops wrap angles already in range
  a = std::fmod(a + kPi, 2 * kPi);
  if (a < 0) a += 2 * kPi;
  return a - kPi;
}

Mat3 rpyToMatrix(double roll, double pitch, double yaw) {
  // Rz(yaw) Ry(pitch) Rx(roll) multiplied out (every validity test builds poses).
  const double cr = std::cos(roll), sr = std::sin(roll), cp = std::cos(pitch), sp = std::sin(pitch);
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  Mat3 R;
  R << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
      sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
      -sp, cp * sr, cp * cr;
  return R;
}

Vec3 matrixToRpy(const Mat3& R) {
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  double roll, yaw;
  if (std::abs(std::cos(pitch)) > 1e-9) {
    roll = std::atan2(R(2, 1), R(2, 2));
    yaw = std::atan2(R(1, 0), R(0, 0));
  } else {  // gimbal lock: put everything in yaw
    roll = 0;
    yaw = std::atan2(-R(0, 1), R(1, 1));
  }
  return {roll, pitch, yaw};
}

Pose makePose(const Vec3& t, double roll, double pitch, double yaw) {
  Pose p = Pose::Identity();
  p.linear() = rpyToMatrix(roll, pitch, yaw);
  p.translation() = t;
  return p;
}

Pose planarPose(double x, double y, double theta, double z) {
  const double c = std::cos(theta), s = std::sin(theta);
  Pose p = Pose::Identity();
  p.linear() << c, -s, 0, s, c, 0, 0, 0, 1;
  p.translation() = Vec3(x, y, z);
  return p;
}

Pose frameFromXZ(const Vec3& origin, const Vec3& x, const Vec3& z) {
  Pose p = Pose::Identity();
  const Vec3 zn = z.normalized(), xn = (x - x.dot(zn) * zn).normalized();
  p.linear().col(0) = xn;
  p.linear().col(1) = zn.cross(xn);
  p.linear().col(2) = zn;
  p.translation() = origin;
  return p;
}

Mat3 expSO3(const Vec3& w) {
  const double a = w.norm();
  if (a < 1e-12) {
    Mat3 W;
    W << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
    return Mat3::Identity() + W;
  }
  return Eigen::AngleAxisd(a, w / a).toRotationMatrix();
}

Vec3 logSO3(const Mat3& R) {
  Eigen::AngleAxisd aa(R);
  double a = aa.angle();
  Vec3 axis = aa.axis();
  if (a > kPi) {
    a = 2 * kPi - a;
    axis = -axis;
  }
  return axis * a;
}

static std::uint64_t splitmix(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

Rng::Rng(std::uint64_t seed) {
  for (auto& s : s_) s = splitmix(seed);
}

std::uint64_t Rng::next() {
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Rng::uniform() { return (next() >> 11) * 0x1.0p-53; }
double Rng::uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
int Rng::uniformInt(int lo, int hi) { return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1)); }

double Rng::normal() {
  // Box-Muller; one value per call keeps the stream simple to reason about.
  double u1 = uniform();
  while (u1 <= 1e-300) u1 = uniform();
  const double u2 = uniform();
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * kPi * u2);
}

Quat Rng::uniformRotation() {
  const double u1 = uniform(), u2 = uniform(), u3 = uniform();
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  return Quat(b * std::cos(2 * kPi * u3), a * std::sin(2 * kPi * u2), a * std::cos(2 * kPi * u2),
              b * std::sin(2 * kPi * u3));
}

Rng Rng::split() { return Rng(next()); }

}  // namespace porter
