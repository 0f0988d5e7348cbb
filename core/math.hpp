#pragma once
// Basic geometric types. SI units, Z up, right-handed; a character faces +X in its own frame.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace porter {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;
using Mat3 = Eigen::Matrix3d;
using Pose = Eigen::Isometry3d;  ///< rigid transform, metres
using VecX = Eigen::VectorXd;    ///< a configuration
using MatX = Eigen::MatrixXd;

constexpr double kPi = 3.14159265358979323846;

/// Angle wrapped into [-pi, pi).
double wrapAngle(double a);

/// Rotation from roll (about X), pitch (about Y), yaw (about Z), applied as R = Rz(yaw) Ry(pitch) Rx(roll).
Mat3 rpyToMatrix(double roll, double pitch, double yaw);
/// Inverse of rpyToMatrix; pitch in [-pi/2, pi/2].
Vec3 matrixToRpy(const Mat3& R);

/// Pose from a translation and roll-pitch-yaw angles.
Pose makePose(const Vec3& t, double roll = 0, double pitch = 0, double yaw = 0);
/// Planar pose (x, y, theta) lifted to 3D at height z.
Pose planarPose(double x, double y, double theta, double z = 0);
/// Pose at origin whose columns are x, z × x, z: z normalised, x made orthogonal to it (a grasp frame from its
/// finger axis and the held surface's outward normal).
Pose frameFromXZ(const Vec3& origin, const Vec3& x, const Vec3& z);

/// Rotation exponential map: axis-angle vector to matrix.
Mat3 expSO3(const Vec3& w);
/// Rotation logarithm: matrix to axis-angle vector (angle in [0, pi]).
Vec3 logSO3(const Mat3& R);

/// Deterministic random numbers. Every random choice of the project flows from one of these, seeded once.
class Rng {
public:
  explicit Rng(std::uint64_t seed = 1);
  std::uint64_t next();                 ///< 64 random bits (xoshiro256**)
  double uniform();                     ///< in [0, 1)
  double uniform(double lo, double hi); ///< in [lo, hi)
  int uniformInt(int lo, int hi);       ///< in [lo, hi] inclusive
  double normal();                      ///< standard normal
  Quat uniformRotation();               ///< uniform on SO(3) (Shoemake)
  Rng split();                          ///< an independent stream derived from this one

private:
  std::uint64_t s_[4];
};

}  // namespace porter
