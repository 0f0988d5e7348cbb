#include "planner/steering/bezier_steering.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace porter::planner {

namespace {

// The arc-length table starts from uniform intervals in u and halves any interval on which 5-point
// Gauss-Legendre disagrees with the sum over its halves by more than kLengthTolerance times the
// control polygon's length: the speed |B'(u)| changes sharply in tight turns and has a kink at a cusp.
constexpr int kTableIntervals = 8;
constexpr double kLengthTolerance = 1e-11;
constexpr int kMaxRefinement = 24;
// Uniform samples in u when searching for the largest curvature, and for the speed's extrema.
constexpr int kCurvatureSamples = 32;
constexpr int kSpeedSamples = 64;
constexpr int kGoldenIterations = 45;
constexpr int kNewtonIterations = 30;

constexpr double kGaussNodes[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                   0.9061798459386640};
constexpr double kGaussWeights[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                     0.4786286704993665, 0.2369268850561891};

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

BezierPath::BezierPath(const std::array<Vec2, 4>& controlPoints) : p_(controlPoints) {
  // The derivative in power form, and the polygon's length, once: the tables below evaluate them hundreds of
  // times (the curve is built for every local path a planner looks at).
  const Vec2 e0 = p_[1] - p_[0], e1 = p_[2] - p_[1], e2 = p_[3] - p_[2];
  d0_ = 3 * e0;
  d1_ = 6 * (e1 - e0);
  d2_ = 3 * (e0 - 2 * e1 + e2);
  polygon_ = e0.norm() + e1.norm() + e2.norm();
  const double tol = kLengthTolerance * polygonLength();
  knots_ = {0.0};
  cumulative_ = {0.0};
  for (int i = 0; i < kTableIntervals; ++i) {
    const double u0 = double(i) / kTableIntervals, u1 = double(i + 1) / kTableIntervals;
    addInterval(u0, u1, lengthBetween(u0, u1), tol, 0);
  }

  // The largest |curvature|: golden-section search around every local maximum of a coarse sampling (a cubic's
  // curvature has few of them, and a near-cusp peak is much narrower than a sample step).
  const int n = kCurvatureSamples;
  std::array<double, kCurvatureSamples + 1> k{};
  for (int j = 0; j <= n; ++j) k[j] = std::abs(curvatureAtParameter(double(j) / n));
  double bestK = *std::max_element(k.begin(), k.end());
  // A cusp (the tangent vanishes) can hide between samples, and on a straight back-and-forth the
  // curvature is zero on both sides of it. The speed is smallest where B'.B'' = 0, so look there.
  for (double u : speedExtrema()) bestK = std::max(bestK, std::abs(curvatureAtParameter(u)));
  if (std::isfinite(bestK)) {
    const double g = (std::sqrt(5.0) - 1) / 2;
    for (int j = 0; j <= n; ++j) {
      if ((j > 0 && k[j] < k[j - 1]) || (j < n && k[j] < k[j + 1])) continue;  // not a local maximum
      double lo = std::max(0.0, double(j - 1) / n), hi = std::min(1.0, double(j + 1) / n);
      double u1 = hi - g * (hi - lo), u2 = lo + g * (hi - lo);
      double k1 = std::abs(curvatureAtParameter(u1)), k2 = std::abs(curvatureAtParameter(u2));
      for (int it = 0; it < kGoldenIterations; ++it) {
        if (k1 > k2) {
          hi = u2, u2 = u1, k2 = k1;
          u1 = hi - g * (hi - lo), k1 = std::abs(curvatureAtParameter(u1));
        } else {
          lo = u1, u1 = u2, k1 = k2;
          u2 = lo + g * (hi - lo), k2 = std::abs(curvatureAtParameter(u2));
        }
      }
      bestK = std::max({bestK, k1, k2});
    }
  }
  maxCurvature_ = bestK;
}

Vec2 BezierPath::point(double u) const {
  const double v = 1 - u;
  return v * v * v * p_[0] + 3 * v * v * u * p_[1] + 3 * v * u * u * p_[2] + u * u * u * p_[3];
}

Vec2 BezierPath::derivative(double u) const { return d0_ + u * (d1_ + u * d2_); }

Vec2 BezierPath::secondDerivative(double u) const { return d1_ + 2 * u * d2_; }

double BezierPath::lengthBetween(double u0, double u1) const {
  const double half = (u1 - u0) / 2, mid = (u0 + u1) / 2;
  double sum = 0;
  for (int k = 0; k < 5; ++k) sum += kGaussWeights[k] * derivative(mid + half * kGaussNodes[k]).norm();
  return sum * half;
}

void BezierPath::addInterval(double u0, double u1, double whole, double tol, int depth) {
  const double mid = (u0 + u1) / 2, left = lengthBetween(u0, mid), right = lengthBetween(mid, u1);
  if (depth >= kMaxRefinement || std::abs(left + right - whole) <= tol) {
    knots_.push_back(mid), cumulative_.push_back(cumulative_.back() + left);
    knots_.push_back(u1), cumulative_.push_back(cumulative_.back() + right);
    return;
  }
  addInterval(u0, mid, left, tol, depth + 1);
  addInterval(mid, u1, right, tol, depth + 1);
}

double BezierPath::polygonLength() const { return polygon_; }

// Roots in (0, 1) of d|B'|^2/du = 2 B'.B'', a cubic: sign changes on a grid, then bisection.
std::vector<double> BezierPath::speedExtrema() const {
  // B'.B'' in power form: (d0 + d1 u + d2 u^2).(d1 + 2 d2 u).
  const double c0 = d0_.dot(d1_), c1 = 2 * d0_.dot(d2_) + d1_.dot(d1_), c2 = 3 * d1_.dot(d2_), c3 = 2 * d2_.dot(d2_);
  const auto f = [&](double u) { return c0 + u * (c1 + u * (c2 + u * c3)); };
  std::vector<double> roots;
  const int n = kSpeedSamples;
  double u0 = 0, f0 = f(0);
  for (int j = 1; j <= n; ++j) {
    const double u1 = double(j) / n, f1 = f(u1);
    if (f0 == 0) roots.push_back(u0);
    else if (f0 * f1 < 0) {
      double lo = u0, hi = u1, flo = f0;
      for (int it = 0; it < 48; ++it) {  // to below 1e-16 of the sample step
        const double mid = (lo + hi) / 2, fm = f(mid);
        if (fm * flo > 0) lo = mid, flo = fm;
        else hi = mid;
      }
      roots.push_back((lo + hi) / 2);
    }
    u0 = u1, f0 = f1;
  }
  return roots;
}

double BezierPath::curvatureAtParameter(double u) const {
  const Vec2 d1 = derivative(u), d2 = secondDerivative(u);
  const double speed2 = d1.squaredNorm();
  // Relative to the control polygon so that the test does not depend on the scene's scale.
  if (speed2 <= 1e-24 * polygon_ * polygon_) return std::numeric_limits<double>::infinity();
  return cross(d1, d2) / (speed2 * std::sqrt(speed2));
}

double BezierPath::parameterAt(double s) const {
  const double L = length();
  if (!(s > 0) || L == 0) return 0;
  if (s >= L) return 1;
  const int last = int(knots_.size()) - 2;
  const int i = std::clamp(
      int(std::upper_bound(cumulative_.begin(), cumulative_.end(), s) - cumulative_.begin()) - 1, 0, last);
  const double base = knots_[i], target = s - cumulative_[i];
  const double span = cumulative_[i + 1] - cumulative_[i];
  double lo = base, hi = knots_[i + 1];
  double u = span > 0 ? base + (hi - base) * target / span : base;
  // Newton on length(base, u) = target, falling back to bisection when a step leaves the bracket
  // (the speed may nearly vanish near a cusp).
  for (int it = 0; it < kNewtonIterations; ++it) {
    const double f = lengthBetween(base, u) - target;
    if (std::abs(f) <= 1e-14 * std::max(1.0, L)) break;
    if (f > 0) hi = u;
    else lo = u;
    const double speed = derivative(u).norm();
    double next = speed > 0 ? u - f / speed : lo - 1;
    if (!(next > lo && next < hi)) next = (lo + hi) / 2;
    u = next;
  }
  return u;
}

PlanarConfig BezierPath::eval(double s) const {
  const double u = parameterAt(s);
  const Vec2 p = point(u);
  Vec2 t = derivative(u);
  // At an exact cusp the tangent vanishes; its limit direction is along the second derivative.
  if (t.squaredNorm() == 0) t = secondDerivative(u);
  return {p.x(), p.y(), wrapAngle(std::atan2(t.y(), t.x()))};
}

double BezierPath::curvature(double s) const { return curvatureAtParameter(parameterAt(s)); }

BezierPath bezierSteer(const PlanarConfig& a, const PlanarConfig& b, double handle) {
  if (!(handle > 0) || !std::isfinite(handle)) throw Error("bezierSteer: handle distance must be positive");
  for (double v : {a.x, a.y, a.theta, b.x, b.y, b.theta})
    if (!std::isfinite(v)) throw Error("bezierSteer: configurations must be finite");
  const Vec2 p0(a.x, a.y), p3(b.x, b.y);
  const Vec2 ha(std::cos(a.theta), std::sin(a.theta)), hb(std::cos(b.theta), std::sin(b.theta));
  return BezierPath({p0, p0 + handle * ha, p3 - handle * hb, p3});
}

BezierSteering::BezierSteering(double handle) : handle_(handle) {
  if (!(handle > 0) || !std::isfinite(handle)) throw Error("BezierSteering: handle distance must be positive");
}

std::unique_ptr<PlanarPath> BezierSteering::steer(const PlanarConfig& from, const PlanarConfig& to) const {
  return std::make_unique<BezierPath>(bezierSteer(from, to, handle_));
}

}  // namespace porter::planner
