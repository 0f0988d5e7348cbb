#pragma once
// Small closed-form pieces shared by the analytic arm solvers. Internal to animation/ik/.
#include <array>
#include <cmath>

#include "core/math.hpp"

namespace porter::animation::ikmath {

/// std::fmod(x, 2 pi), bit for bit, without the libm call when |x| < 4 pi (the solvers' angles): the quotient
/// is then 0 or +-1 and the remainder x -+ 2 pi is exact (Sterbenz). x = -2 pi keeps fmod's -0.
inline double fmod2Pi(double x) {
  constexpr double P = 2 * kPi;
  if (x >= 0 && x < 2 * P) return x < P ? x : x - P;
  if (x < 0 && x > -2 * P && x != -P) return x > -P ? x : x + P;
  return std::fmod(x, P);
}

/// core's wrapAngle (into [-pi, pi)), same bits, inline and with fmod2Pi: the solvers wrap sums like a + pi
/// of angles already in range, so half their wraps would otherwise call fmod.
inline double wrap(double a) {
  if (a >= -kPi && a < kPi) return a;
  a = fmod2Pi(a + kPi);
  if (a < 0) a += 2 * kPi;
  return a - kPi;
}

/// a * b for rigid poses with Eigen 3.4's bits (SSE2: rows 0-1 of each column one packet summed in order, row
/// 2 scalar summed as x0 + (x1 + x2)) at half its instructions: Eigen's Isometry product goes through 4x4
/// blocks, not inlined. The arm solvers chain a dozen per call (test: InlineComposeIsEigensProductBitForBit).
inline Pose compose(const Pose& a, const Pose& b) {
  const auto& A = a.matrix();
  const auto& B = b.matrix();
  Pose r;
  auto& m = r.matrix();
  for (int j = 0; j < 4; ++j) {
    const double b0 = B(0, j), b1 = B(1, j), b2 = B(2, j);
    m(0, j) = (A(0, 0) * b0 + A(0, 1) * b1) + A(0, 2) * b2;
    m(1, j) = (A(1, 0) * b0 + A(1, 1) * b1) + A(1, 2) * b2;
    m(2, j) = A(2, 0) * b0 + (A(2, 1) * b1 + A(2, 2) * b2);
    m(3, j) = 0;
  }
  m(0, 3) += A(0, 3), m(1, 3) += A(1, 3), m(2, 3) += A(2, 3), m(3, 3) = 1;
  return r;
}

/// Roots x in [-pi, pi) of a cos x + b sin x = c. Returns how many (0, 1 or 2); a double root counts once.
/// `slack` lets |c| exceed hypot(a, b) by that relative amount (rounding at full stretch) and clamps.
inline int solveTrig(double a, double b, double c, std::array<double, 2>& x, double slack = 1e-12) {
  const double r = std::hypot(a, b);
  if (r < 1e-14) return 0;
  double k = c / r;
  if (std::abs(k) > 1 + slack) return 0;
  k = std::clamp(k, -1.0, 1.0);
  const double d = std::atan2(b, a), h = std::acos(k);
  x[0] = wrap(d + h);
  if (h == 0 || h == kPi) return 1;
  x[1] = wrap(d - h);
  return 2;
}

/// Angle x about unit axis w that turns u onto v (Paden–Kahan subproblem 1); u, v need not be perpendicular
/// to w. Returns false when the projection of u or v on the plane normal to w vanishes (any x does).
inline bool rotationAbout(const Vec3& w, const Vec3& u, const Vec3& v, double& x) {
  const Vec3 up = u - w * w.dot(u), vp = v - w * w.dot(v);
  if (up.norm() < 1e-12 || vp.norm() < 1e-12) return false;
  x = std::atan2(w.dot(up.cross(vp)), up.dot(vp));
  return true;
}

/// The two Euler triples (a0, a1, a2) with R = Rz(a2) Ry(a1) Rx(a0) (core/joint.hpp): index 0 has
/// cos a1 >= 0, index 1 is (a0 + pi, pi - a1, a2 + pi), all wrapped into [-pi, pi).
inline std::array<Vec3, 2> eulerZyx(const Mat3& R) {
  const double a1 = std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0)));
  const double a0 = std::atan2(R(2, 1), R(2, 2)), a2 = std::atan2(R(1, 0), R(0, 0));
  return {Vec3(a0, a1, a2), Vec3(wrap(a0 + kPi), wrap(kPi - a1), wrap(a2 + kPi))};
}

/// The representative a + 2 pi k within [lo - tol, hi + tol] closest to `near`; false when there is none.
inline bool angleWithin(double a, double lo, double hi, double near, double tol, double& out) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    out = near + wrapAngle(a - near);  // a wrapping joint: follow the reference
    return true;
  }
  bool found = false;
  const double base = a + 2 * kPi * std::round((near - a) / (2 * kPi));
  for (int k = -2; k <= 2; ++k) {
    const double c = base + 2 * kPi * k;
    if (c < lo - tol || c > hi + tol) continue;
    if (!found || std::abs(c - near) < std::abs(out - near)) out = c;
    found = true;
  }
  return found;
}

}  // namespace porter::animation::ikmath
