#include "animation/ik/human_arm_ik.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "animation/ik/ik_math.hpp"
#include "core/error.hpp"
#include "core/kinematics.hpp"

namespace porter::animation {

namespace {

// Tuning constants, in one place.
constexpr double kLimitTol = 1e-10;      // rad: slack on a limit when reading angles at a chosen swivel
constexpr double kBoundaryInset = 1e-9;  // rad: a swivel on an interval's end is moved this far inside
constexpr double kVerifyTol = 1e-7;      // m and rad: the closing FK check that guards "never a wrong pose"
constexpr double kRootMerge = 1e-13;     // rad: limit roots closer than this are one

using ikmath::angleWithin;
using ikmath::compose;
using ikmath::eulerZyx;
using ikmath::solveTrig;
using ikmath::wrap;

Mat3 rotAbout(const Vec3& axis, double a) { return Eigen::AngleAxisd(a, axis).toRotationMatrix(); }

double trace(const Mat3& a, const Mat3& b) { return a.cwiseProduct(b).sum(); }  // tr(a^T b)

// Euler triple `a` within the limits (per angle, the representative nearest `near`); false if outside.
bool fitLimits(const Vec3& a, const double* lo, const double* hi, const Vec3& near, double tol, Vec3& out) {
  for (int i = 0; i < 3; ++i)
    if (!angleWithin(a[i], lo[i], hi[i], near[i], tol, out[i])) return false;
  return true;
}

// One of the two Euler triples of R within limits, the one nearest `near`; false when neither fits.
bool eulerWithin(const Mat3& R, const double* lo, const double* hi, const Vec3& near, double tol, Vec3& out) {
  bool found = false;
  for (const Vec3& a : eulerZyx(R)) {
    Vec3 c;
    if (!fitLimits(a, lo, hi, near, tol, c)) continue;
    if (!found || (c - near).cwiseAbs().sum() < (out - near).cwiseAbs().sum()) out = c;
    found = true;
  }
  return found;
}

// Whether eulerWithin(R, lo, hi, 0, 0, ...) would find a triple, without choosing between the two: each angle
// is computed only when a test needs it (the interval scans ask this at every arc's midpoint).
bool eulerFits(const Mat3& R, const double* lo, const double* hi) {
  double unused;
  auto in = [&](int i, double a) { return angleWithin(a, lo[i], hi[i], 0, 0, unused); };
  const double a0 = std::atan2(R(2, 1), R(2, 2));
  const bool x0 = in(0, a0), y0 = in(0, wrap(a0 + kPi));  // triples 0 and 1 of eulerZyx
  if (!x0 && !y0) return false;
  const double a1 = std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0)));
  const bool x1 = x0 && in(1, a1), y1 = y0 && in(1, wrap(kPi - a1));
  if (!x1 && !y1) return false;
  const double a2 = std::atan2(R(1, 0), R(0, 0));
  return (x1 && in(2, a2)) || (y1 && in(2, wrap(a2 + kPi)));
}

// Roots in phi of "an Euler angle of M0 + cos(phi) Mc + sin(phi) Ms equals one of its limits". With
// R = Rz(a2) Ry(a1) Rx(a0): sin a1 = -R20, tan a0 = R21 / R22, tan a2 = R10 / R00, so each limit b is one
// linear equation in (cos phi, sin phi). The tangent forms also catch a = b + pi (the other Euler branch);
// a spurious root only splits an arc in two, never hides a boundary.
/// A joint's three limits (Euler angles), with their cosines and sines.
struct Limits {
  const double *lo, *hi, *cosLo, *sinLo, *cosHi, *sinHi;
};

// Appends to roots[count...] (room for 12 more).
void limitRoots(const Mat3& M0, const Mat3& Mc, const Mat3& Ms, const Limits& L, double* roots, int& count) {
  std::array<double, 2> x;
  auto add = [&](double a, double b, double c) {
    const int k = solveTrig(a, b, c, x, 0);
    for (int i = 0; i < k; ++i) roots[count++] = x[i];
  };
  for (int side = 0; side < 2; ++side) {
    const double* lim = side ? L.hi : L.lo;
    const double* cs = side ? L.cosHi : L.cosLo;
    const double* sn = side ? L.sinHi : L.sinLo;
    if (std::isfinite(lim[1])) add(-Mc(2, 0), -Ms(2, 0), sn[1] + M0(2, 0));
    if (std::isfinite(lim[0])) {
      const double cb = cs[0], sb = sn[0];
      add(Mc(2, 1) * cb - Mc(2, 2) * sb, Ms(2, 1) * cb - Ms(2, 2) * sb, -(M0(2, 1) * cb - M0(2, 2) * sb));
    }
    if (std::isfinite(lim[2])) {
      const double cb = cs[2], sb = sn[2];
      add(Mc(1, 0) * cb - Mc(0, 0) * sb, Ms(1, 0) * cb - Ms(0, 0) * sb, -(M0(1, 0) * cb - M0(0, 0) * sb));
    }
  }
}

// The point of [lo, hi] nearest (on the circle) to phi; `dist` receives the circular distance.
double nearestIn(const Vec2& iv, double phi, double& dist) {
  const double lo = iv[0], hi = iv[1];
  const double t = lo + ikmath::fmod2Pi(ikmath::fmod2Pi(phi - lo) + 2 * kPi);  // in [lo, lo + 2 pi)
  if (t <= hi) {
    dist = 0;
    return t;
  }
  const double inset = std::min(kBoundaryInset, (hi - lo) / 2);
  const double dHi = t - hi, dLo = lo + 2 * kPi - t;
  dist = std::min(dHi, dLo);
  return dHi <= dLo ? hi - inset : lo + inset;
}

}  // namespace

struct HumanArmIK::Branch {
  double elbow = 0;
  Mat3 S0, Sc, Ss;  // shoulder rotation Rs(phi) = S0 + cos(phi) Sc + sin(phi) Ss
  Mat3 W0, Wc, Ws;  // wrist rotation, same form
  // Feasible arcs: at most one per pair of limit roots (each is followed by an infeasible arc), 24 roots.
  std::array<Vec2, 12> intervals;
  int numIntervals = 0;
};

struct HumanArmIK::Target {
  Pose shoulderFrame, target;
  Vec3 n, u, v;  // shoulder->wrist direction and the swivel basis, shoulder frame
  Mat3 hand;     // hand orientation in the shoulder frame
  Angles previous;
  std::array<Branch, 2> branches;
  int numBranches = 0;
};

HumanArmIK::HumanArmIK(const Model& model, const Arm& arm, HumanArmComfort comfort) {
  if (arm.joints.size() != 3)
    throw Error("HumanArmIK: arm '" + arm.name + "' needs 3 joints (shoulder, elbow, wrist), has " +
                std::to_string(arm.joints.size()));
  joints_ = arm.joints;
  shoulder_ = model.joint(joints_[0]);
  elbow_ = model.joint(joints_[1]);
  wrist_ = model.joint(joints_[2]);
  if (shoulder_.type != JointType::Spherical || elbow_.type != JointType::Revolute ||
      wrist_.type != JointType::Spherical)
    throw Error("HumanArmIK: arm '" + arm.name + "' must be spherical, revolute, spherical");
  // Joint k moves body k: the chain must be shoulder -> elbow -> wrist -> effector.
  if (elbow_.parent != joints_[0] || wrist_.parent != joints_[1])
    throw Error("HumanArmIK: arm '" + arm.name + "' joints are not a chain");
  if (arm.effector < 0 || arm.effector >= static_cast<int>(model.frames().size()) ||
      model.frames()[arm.effector].body != joints_[2])
    throw Error("HumanArmIK: arm '" + arm.name + "' effector frame is not on the wrist's body");
  above_ = model.chainTo(joints_[0]);
  above_.pop_back();
  grip_ = model.frames()[arm.effector].placement;
  gripInv_ = grip_.inverse();

  for (int i = 0; i < 3; ++i) {
    lower_[i] = shoulder_.lower[i], upper_[i] = shoulder_.upper[i];
    lower_[4 + i] = wrist_.lower[i], upper_[4 + i] = wrist_.upper[i];
  }
  lower_[3] = elbow_.lower[0], upper_[3] = elbow_.upper[0];
  for (int i = 0; i < 7; ++i) {
    cosLower_[i] = std::cos(lower_[i]), sinLower_[i] = std::sin(lower_[i]);
    cosUpper_[i] = std::cos(upper_[i]), sinUpper_[i] = std::sin(upper_[i]);
  }

  // |p(theta)|^2 for the wrist centre p(theta) = e + Re Rot(w, theta) f in the upper-arm frame.
  const Vec3 e = elbow_.placement.translation(), f = wrist_.placement.translation();
  const Vec3 w = elbow_.axis.normalized();
  elbow_.axis = w;
  const Vec3 el = elbow_.placement.linear().transpose() * e;
  trigA_ = w.dot(f) * w.dot(el);
  trigB_ = el.dot(f) - trigA_;
  trigC_ = el.dot(w.cross(f));
  lenSq_ = e.squaredNorm() + f.squaredNorm();
  axisInUpper_ = elbow_.placement.linear() * w;
  if (axisInUpper_.cross(e).norm() < 0.1 * e.norm() || w.cross(f).norm() < 0.1 * f.norm())
    throw Error("HumanArmIK: arm '" + arm.name + "' elbow axis runs along a segment");

  // Wrist-distance range over the elbow's limits: ends of the range and the stationary angles.
  const double lo = std::isfinite(lower_[3]) ? lower_[3] : -kPi, hi = std::isfinite(upper_[3]) ? upper_[3] : kPi;
  minDist_ = 1e300, maxDist_ = 0;
  const double d0 = std::atan2(trigC_, trigB_);
  for (double t : {lo, hi, d0, d0 + kPi, d0 - kPi, d0 + 2 * kPi, d0 - 2 * kPi}) {
    if (t < lo || t > hi) continue;
    const double d = std::sqrt(std::max(0.0, lenSq_ + 2 * (trigA_ + trigB_ * std::cos(t) + trigC_ * std::sin(t))));
    minDist_ = std::min(minDist_, d);
    maxDist_ = std::max(maxDist_, d);
  }
  const double mid = (lo + hi) / 2;
  bendSign_ = e.dot(localFrame(rotAbout(w, mid)).col(2)) < 0 ? -1 : 1;

  // Swivel reference from the model at its neutral configuration, in the shoulder joint frame: forward (+X of
  // the character), "down" normal to it, and which side is out (the shoulder's side of the root).
  Data data(model);
  forwardKinematics(model, data, model.neutral());
  const Pose& sf = data.jointFrames[joints_[0]];
  const Mat3 toShoulder = sf.linear().transpose();
  const double side = (data.bodyPoses[0].inverse() * sf.translation()).y();
  refAxis_ = (toShoulder * Vec3::UnitX()).normalized();
  const Vec3 down = toShoulder * -Vec3::UnitZ();
  refZero_ = (down - down.dot(refAxis_) * refAxis_).normalized();
  const Vec3 out = toShoulder * Vec3(0, side < 0 ? -1 : 1, 0);
  outSign_ = out.dot(refAxis_.cross(refZero_)) < 0 ? -1 : 1;

  // Comfort rotations.
  VecX p = comfort.posture;
  if (p.size() == 0) {
    p.resize(7);
    p << shoulder_.neutral(), elbow_.neutral(), wrist_.neutral();
  }
  if (p.size() != 7) throw Error("HumanArmIK: comfort posture needs 7 angles");
  neutral_ << shoulder_.neutral(), elbow_.neutral(), wrist_.neutral();
  comfortShoulder_ = shoulder_.motion(p.segment(0, 3)).linear();
  comfortWrist_ = wrist_.motion(p.segment(4, 3)).linear();
  shoulderWeight_ = comfort.shoulderWeight;
  wristWeight_ = comfort.wristWeight;
}

Mat3 HumanArmIK::localFrame(const Mat3& bend) const {
  // Upper-arm frame basis: x to the wrist centre, y the elbow axis (normal part), z = x × y in the arm plane.
  const Vec3 p = elbow_.placement.translation() + elbow_.placement.linear() * (bend * wrist_.placement.translation());
  Mat3 L;
  L.col(0) = p.normalized();
  L.col(1) = (axisInUpper_ - axisInUpper_.dot(L.col(0)) * L.col(0)).normalized();
  L.col(2) = L.col(0).cross(L.col(1));
  return L;
}

Vec3 HumanArmIK::swivelZero(const Vec3& n) const {
  // The reference "down" carried from the forward axis to n by the shortest rotation (Rodrigues with
  // k = a × n, |k| = sin): continuous in n except at n = -forward, where refZero is already normal to n.
  const double c = refAxis_.dot(n);
  Vec3 u = refZero_;
  if (c > -1 + 1e-12) {
    const Vec3 k = refAxis_.cross(n);
    u = refZero_ * c + k.cross(refZero_) + k * (k.dot(refZero_) / (1 + c));
  }
  return (u - u.dot(n) * n).normalized();
}

Pose HumanArmIK::shoulderFrame(const Model& model, const VecX& q, const Pose& baseForFK) const {
  if (q.size() != model.nq()) throw Error("HumanArmIK: configuration size " + std::to_string(q.size()) +
                                          ", model nq " + std::to_string(model.nq()));
  // Same products (compose has Eigen's bits), in the same order, as forwardKinematics, so the solution closes
  // with core's FK.
  Pose pose = baseForFK;
  for (int k : above_) {
    const Joint& j = model.joint(k);
    pose = compose(compose(pose, j.placement), j.motion(q.segment(j.idxQ, j.nq)));
  }
  return compose(pose, shoulder_.placement);
}

bool HumanArmIK::prepare(const Pose& shoulderFrame, const Pose& target, const Angles& arm, Target& t) const {
  t.shoulderFrame = shoulderFrame;
  t.target = target;
  t.previous = arm;
  const Pose toShoulder = shoulderFrame.inverse();
  const Vec3 c = toShoulder * compose(target, gripInv_).translation();  // the wrist centre
  t.hand = toShoulder.linear() * target.linear() * gripInv_.linear();
  const double d = c.norm();
  t.numBranches = 0;
  if (d < 1e-9) return false;
  t.n = c / d;
  t.u = swivelZero(t.n);
  t.v = outSign_ * t.n.cross(t.u);

  // Elbow angle from the shoulder–wrist distance alone (Tolani et al. 2000): B cos + C sin = (d^2 - lenSq) / 2 - A.
  std::array<double, 2> roots;
  const int k = solveTrig(trigB_, trigC_, (d * d - lenSq_) / 2 - trigA_, roots);
  for (int i = 0; i < k; ++i) {
    Branch& b = t.branches[t.numBranches];
    if (!angleWithin(roots[i], lower_[3], upper_[3], arm[3], kLimitTol, b.elbow)) continue;
    // Rs maps the local basis L onto (n, Y, Z), Z = bendSign (cos u + sin v) the bend direction, Y = Z × n.
    const Mat3 bend = rotAbout(elbow_.axis, b.elbow);
    const Mat3 L = localFrame(bend);
    const Vec3 zc = bendSign_ * t.u, zs = bendSign_ * t.v;
    b.S0 = t.n * L.col(0).transpose();
    b.Sc = zc.cross(t.n) * L.col(1).transpose() + zc * L.col(2).transpose();
    b.Ss = zs.cross(t.n) * L.col(1).transpose() + zs * L.col(2).transpose();
    // Rw = (Rs K)^T H with K the fixed elbow-to-wrist rotation, so it has the same form.
    const Mat3 K = elbow_.placement.linear() * bend * wrist_.placement.linear();
    b.W0 = K.transpose() * b.S0.transpose() * t.hand;
    b.Wc = K.transpose() * b.Sc.transpose() * t.hand;
    b.Ws = K.transpose() * b.Ss.transpose() * t.hand;
    ++t.numBranches;
  }
  return t.numBranches > 0;
}

bool HumanArmIK::feasible(const Branch& b, double phi) const {
  // The wrist first: its limits are the tighter, it refuses about two arcs in three (the shoulder one in three).
  const double c = std::cos(phi), s = std::sin(phi);
  return eulerFits(b.W0 + c * b.Wc + s * b.Ws, lower_ + 4, upper_ + 4) &&
         eulerFits(b.S0 + c * b.Sc + s * b.Ss, lower_, upper_);
}

void HumanArmIK::intervals(Branch& b) const {
  // Feasible swivel set: the limit roots cut the circle into arcs, on each of which every angle stays on one
  // side of each of its limits, so one test at the arc's midpoint classifies the whole arc.
  double r[24];
  int count = 0;
  limitRoots(b.S0, b.Sc, b.Ss, {lower_, upper_, cosLower_, sinLower_, cosUpper_, sinUpper_}, r, count);
  limitRoots(b.W0, b.Wc, b.Ws, {lower_ + 4, upper_ + 4, cosLower_ + 4, sinLower_ + 4, cosUpper_ + 4, sinUpper_ + 4},
             r, count);
  std::sort(r, r + count);
  const int n = static_cast<int>(std::unique(r, r + count, [](double x, double y) { return y - x < kRootMerge; }) - r);
  b.numIntervals = 0;
  auto push = [&b](double lo, double hi) { b.intervals[b.numIntervals++] = Vec2(lo, hi); };
  if (n == 0) {
    if (feasible(b, 0)) push(-kPi, kPi);
    return;
  }
  if (n == 1) {
    if (feasible(b, r[0] + kPi)) push(r[0], r[0] + 2 * kPi);
    return;
  }
  bool ok[24];
  for (int i = 0; i < n; ++i) {
    const double a = r[i], z = i + 1 < n ? r[i + 1] : r[0] + 2 * kPi;
    ok[i] = feasible(b, (a + z) / 2);
  }
  // Start after an infeasible arc so that runs of feasible arcs (split by spurious roots) merge, wrap included.
  int start = -1;
  for (int i = 0; i < n; ++i)
    if (!ok[(i + n - 1) % n]) {
      start = i;
      break;
    }
  if (start < 0) {
    push(-kPi, kPi);
    return;
  }
  for (int m = 0; m < n;) {
    const int i = (start + m) % n;
    if (!ok[i]) {
      ++m;
      continue;
    }
    const double lo = r[i];
    double hi = lo;
    while (m < n && ok[(start + m) % n]) {
      const int j = (start + m) % n;
      hi += j + 1 < n ? r[j + 1] - r[j] : r[0] + 2 * kPi - r[j];
      ++m;
    }
    push(lo, hi);
  }
}

bool HumanArmIK::anyFeasible(const Branch& b) const {
  // The arcs of intervals(), longest first (a feasible set is usually one long arc), stopping at the first
  // feasible midpoint.
  std::array<double, 26> r;
  int n = 0;
  limitRoots(b.S0, b.Sc, b.Ss, {lower_, upper_, cosLower_, sinLower_, cosUpper_, sinUpper_}, r.data(), n);
  limitRoots(b.W0, b.Wc, b.Ws, {lower_ + 4, upper_ + 4, cosLower_ + 4, sinLower_ + 4, cosUpper_ + 4, sinUpper_ + 4},
             r.data(), n);
  if (n < 2) return feasible(b, n == 0 ? 0.0 : r[0] + kPi);
  std::sort(r.begin(), r.begin() + n);
  r[n] = r[0] + 2 * kPi;
  std::array<std::pair<double, double>, 25> arcs;  // (length, midpoint)
  for (int i = 0; i < n; ++i) arcs[i] = {r[i + 1] - r[i], (r[i] + r[i + 1]) / 2};
  std::sort(arcs.begin(), arcs.begin() + n, [](const auto& x, const auto& y) { return x.first > y.first; });
  for (int i = 0; i < n; ++i) {
    if (arcs[i].first < kRootMerge) break;  // merged roots: no arc between them
    if (feasible(b, arcs[i].second)) return true;
  }
  return false;
}

bool HumanArmIK::reachable(const Pose& shoulderFrame, const Pose& target) const {
  Target t;
  if (!prepare(shoulderFrame, target, neutral_, t)) return false;
  // First the comfort swivel (solveArm's choice when it is feasible), which the grasp filter's targets mostly
  // allow (87 %): a feasible swivel lies on a feasible arc, so no roots are needed then.
  for (int i = 0; i < t.numBranches; ++i)
    if (feasible(t.branches[i], comfortSwivel(t.branches[i]))) return true;
  for (int i = 0; i < t.numBranches; ++i)
    if (anyFeasible(t.branches[i])) return true;
  return false;
}

void HumanArmIK::comfortTerms(const Branch& b, double& a, double& s) const {
  a = shoulderWeight_ * trace(comfortShoulder_, b.Sc) + wristWeight_ * trace(comfortWrist_, b.Wc);
  s = shoulderWeight_ * trace(comfortShoulder_, b.Ss) + wristWeight_ * trace(comfortWrist_, b.Ws);
}

double HumanArmIK::comfortSwivel(const Branch& b) const {
  double a, s;
  comfortTerms(b, a, s);
  return std::atan2(s, a);  // the maximum of a cos(phi) + s sin(phi)
}

bool HumanArmIK::anglesAt(const Branch& b, double phi, const Angles& previous, Angles& arm) const {
  const double c = std::cos(phi), s = std::sin(phi);
  Vec3 as, aw;
  if (!eulerWithin(b.S0 + c * b.Sc + s * b.Ss, lower_, upper_, previous.segment<3>(0), kLimitTol, as)) return false;
  if (!eulerWithin(b.W0 + c * b.Wc + s * b.Ws, lower_ + 4, upper_ + 4, previous.segment<3>(4), kLimitTol, aw))
    return false;
  arm << as, b.elbow, aw;
  return true;
}

IkResult HumanArmIK::finish(const Target& t, double phi, const Angles& sol, VecX& arm) const {
  IkResult res;
  // Closing check with the joints' own motions: a degenerate input must fail, not return a wrong pose.
  Pose hand = compose(t.shoulderFrame, shoulder_.motion(sol.segment(0, 3)));
  for (const Pose& p : {elbow_.placement, elbow_.motion(sol.segment(3, 1)), wrist_.placement, wrist_.motion(sol.segment(4, 3)), grip_})
    hand = compose(hand, p);
  const double ep = (hand.translation() - t.target.translation()).norm();
  const double er = logSO3(hand.linear().transpose() * t.target.linear()).norm();
  if (!(ep < kVerifyTol && er < kVerifyTol)) {
    res.status = IkResult::OutOfReach;
    return res;
  }
  arm = sol;
  res.status = IkResult::Ok;
  res.swivel = wrapAngle(phi);
  return res;
}

HumanArmIK::Angles HumanArmIK::previousAngles(const VecX& arm, const IkOptions& opt) const {
  if (opt.previous.size() != 0 && opt.previous.size() != 7)
    throw Error("HumanArmIK: IkOptions::previous has " + std::to_string(opt.previous.size()) + " angles, expected 7");
  if (opt.previous.size() == 7) return opt.previous;
  if (arm.size() == 7) return arm;
  return neutral_;
}

IkResult HumanArmIK::solveArm(const Pose& shoulderFrame, const Pose& target, VecX& arm, const IkOptions& opt) const {
  const Angles previous = previousAngles(arm, opt);
  Target t;
  IkResult res;
  if (!prepare(shoulderFrame, target, previous, t)) return res;  // OutOfReach

  int best = -1;
  double bestPhi = 0, bestValue = -1e300;
  int solutions = 0;
  for (int i = 0; i < t.numBranches; ++i) {
    Branch& b = t.branches[i];
    intervals(b);
    if (b.numIntervals == 0) continue;
    ++solutions;
    // Objective a cos(phi) + b sin(phi): comfort traces plus the pull towards the previous swivel.
    double a, s;
    comfortTerms(b, a, s);
    const Vec2* candidates = b.intervals.data();  // the intervals the swivel may take
    int numCandidates = b.numIntervals;
    if (opt.previousSwivel) {
      const double p = *opt.previousSwivel;
      a += opt.continuityWeight * std::cos(p);
      s += opt.continuityWeight * std::sin(p);
      // Stay on the interval holding (or nearest to) the previous swivel: no jump across an infeasible gap.
      double bestD = 1e300;
      for (int k = 0; k < b.numIntervals; ++k) {
        double dist;
        nearestIn(b.intervals[k], p, dist);
        if (dist < bestD) bestD = dist, candidates = &b.intervals[k], numCandidates = 1;
      }
    }
    // The objective is rho cos(phi - phi*): its maximum on a set is the point nearest phi*.
    const double target = std::atan2(s, a);
    double phi = 0, bestD = 1e300;
    for (int k = 0; k < numCandidates; ++k) {
      double dist;
      const double x = nearestIn(candidates[k], target, dist);
      if (dist < bestD) bestD = dist, phi = x;
    }
    const double value = a * std::cos(phi) + s * std::sin(phi) + opt.continuityWeight * std::cos(b.elbow - previous[3]);
    if (value > bestValue) bestValue = value, bestPhi = phi, best = i;
  }
  if (best < 0) {
    res.status = IkResult::JointLimits;
    return res;
  }
  Angles sol;
  if (anglesAt(t.branches[best], bestPhi, previous, sol)) res = finish(t, bestPhi, sol, arm);
  else res.status = IkResult::JointLimits;
  res.solutions = solutions;
  return res;
}

IkResult HumanArmIK::solveWithSwivel(const Pose& shoulderFrame, const Pose& target, double phi, VecX& arm,
                                     const IkOptions& opt) const {
  const Angles previous = previousAngles(arm, opt);
  Target t;
  IkResult res;
  if (!prepare(shoulderFrame, target, previous, t)) return res;
  int best = -1;
  Angles sol, bestSol;
  for (int i = 0; i < t.numBranches; ++i) {
    if (!anglesAt(t.branches[i], phi, previous, sol)) continue;
    if (best < 0 || std::abs(t.branches[i].elbow - previous[3]) < std::abs(t.branches[best].elbow - previous[3]))
      best = i, bestSol = sol;
  }
  if (best < 0) {
    res.status = IkResult::JointLimits;
    return res;
  }
  res = finish(t, phi, bestSol, arm);
  res.solutions = 1;
  return res;
}

std::vector<SwivelInterval> HumanArmIK::swivelIntervals(const Pose& shoulderFrame, const Pose& target) const {
  Target t;
  std::vector<SwivelInterval> out;
  if (!prepare(shoulderFrame, target, neutral_, t)) return out;
  for (int i = 0; i < t.numBranches; ++i) {
    Branch& b = t.branches[i];
    intervals(b);
    for (int k = 0; k < b.numIntervals; ++k) out.push_back(SwivelInterval{b.intervals[k][0], b.intervals[k][1], b.elbow});
  }
  return out;
}

double HumanArmIK::swivelOf(const VecX& arm) const {
  const Mat3 Rs = shoulder_.motion(arm.segment(0, 3)).linear();
  const Mat3 L = localFrame(rotAbout(elbow_.axis, arm[3]));
  const Vec3 n = Rs * L.col(0), bend = bendSign_ * (Rs * L.col(2));
  const Vec3 u = swivelZero(n), v = outSign_ * n.cross(u);
  return std::atan2(bend.dot(v), bend.dot(u));
}

IkResult HumanArmIK::solve(const Model& model, VecX& q, const Pose& baseForFK, const Pose& target,
                           const IkOptions& opt) const {
  const Pose sf = shoulderFrame(model, q, baseForFK);
  const Joint& js = model.joint(joints_[0]);
  const Joint& je = model.joint(joints_[1]);
  const Joint& jw = model.joint(joints_[2]);
  VecX arm(7);
  arm << q.segment(js.idxQ, 3), q.segment(je.idxQ, 1), q.segment(jw.idxQ, 3);
  const IkResult r = solveArm(sf, target, arm, opt);
  if (r.ok()) {
    q.segment(js.idxQ, 3) = arm.segment(0, 3);
    q[je.idxQ] = arm[3];
    q.segment(jw.idxQ, 3) = arm.segment(4, 3);
  }
  return r;
}

}  // namespace porter::animation
