// Clip analysis: foot names, (v, omega), gait cycle and phase on synthetic walks with known answers and on the
// 12 CMU walking clips, checked against values computed here in other ways.
#include "animation/motion/clip_analysis.hpp"
#include "core/error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

using namespace porter;
using namespace porter::animation;

namespace {

const std::string kShared = PORTER_SHARED_DIR;
const std::string kMocap = kShared + "/data/mocap";

bool haveSharedData() { return std::filesystem::exists(kShared + "/data"); }

Skeleton skeletonNamed(const std::vector<std::string>& names) {
  Skeleton s;
  for (size_t i = 0; i < names.size(); ++i) s.joints.push_back({names[i], i == 0 ? -1 : 0, Vec3::Zero(), {}, {}});
  return s;
}

double circularDistance(double a, double b) {  // on [0, 1)
  const double d = std::abs(a - b) - std::floor(std::abs(a - b));
  return std::min(d, 1 - d);
}

// ---- A synthetic walk with known answers: root on an arc, feet planted and swung on a fixed gait. ----

struct WalkSpec {
  double v = 1.2, omega = 0, cycle = 1.1, leftStrike = 0.3;  // leftStrike: one of the left heel strike times
  double duration = 5.0, startup = 0.0, stop = 0.0;          // seconds of speeding up from rest / slowing to rest
  std::string left = "LeftFoot", right = "RightFoot";
};

Clip syntheticWalk(const WalkSpec& w) {
  const double dt = 1.0 / 30;
  const int frames = int(std::round(w.duration / dt)) + 1;
  // Path at a fine step: speed ramps up and down smoothly; the curvature omega / v is constant.
  const int sub = 50;
  const double h = dt / sub;
  auto speedAt = [&](double t) {
    double s = 1;
    if (w.startup > 0 && t < w.startup) s = std::sin(0.5 * kPi * t / w.startup);
    if (w.stop > 0 && t > w.duration - w.stop) s = std::min(s, std::sin(0.5 * kPi * (w.duration - t) / w.stop));
    return w.v * std::max(0.0, s);
  };
  std::vector<Vec2> path;
  std::vector<double> yaw;
  Vec2 p(0.5, -0.2);
  double th = 0.3;
  for (int i = 0; i <= (frames - 1) * sub + 2 * sub; ++i) {
    if (i % sub == 0) {
      path.push_back(p);
      yaw.push_back(th);
    }
    const double s = speedAt(i * h);
    p += s * h * Vec2(std::cos(th), std::sin(th));
    th += w.omega / w.v * s * h;
  }
  // Path and heading at any time (before 0: extended backwards at rest).
  auto pathAt = [&](double t) {
    const double s = std::clamp(t / dt, 0.0, double(path.size() - 1));
    const size_t i = std::min(size_t(s), path.size() - 2);
    return Vec2((1 - (s - i)) * path[i] + (s - i) * path[i + 1]);
  };
  auto yawAt = [&](double t) {
    const double s = std::clamp(t / dt, 0.0, double(yaw.size() - 1));
    const size_t i = std::min(size_t(s), yaw.size() - 2);
    return (1 - (s - i)) * yaw[i] + (s - i) * yaw[i + 1];
  };
  // A foot: planted from its heel strike for 60 % of the cycle, then swung to the next strike.
  auto footAt = [&](double t, double firstStrike, double side) {
    const double k = std::floor((t - firstStrike) / w.cycle);
    const double strike = firstStrike + k * w.cycle, u = (t - strike) / w.cycle;
    auto planted = [&](double ts) {
      const double a = yawAt(ts);
      const Vec2 fwd(std::cos(a), std::sin(a)), left(-std::sin(a), std::cos(a));
      const Vec2 xy = pathAt(ts) + 0.25 * speedAt(ts) * w.cycle * fwd + side * 0.1 * left;
      return Vec3(xy.x(), xy.y(), 0.08);
    };
    if (u < 0.6) return planted(strike);
    const double s = (u - 0.6) / 0.4, e = s * s * (3 - 2 * s);
    Vec3 f = (1 - e) * planted(strike) + e * planted(strike + w.cycle);
    f.z() += 0.12 * std::sin(kPi * s);
    return f;
  };

  Clip c;
  c.name = "synthetic";
  c.frameTime = dt;
  using C = Channel;
  c.skeleton.joints = {{"Hips", -1, Vec3::Zero(), {C::Xposition, C::Yposition, C::Zposition, C::Zrotation}, {}},
                       {w.left, 0, Vec3(0, 0.1, -0.8), {C::Xposition, C::Yposition, C::Zposition}, {}},
                       {w.right, 0, Vec3(0, -0.1, -0.8), {C::Xposition, C::Yposition, C::Zposition}, {}}};
  const double firstLeft = w.leftStrike - std::ceil(w.leftStrike / w.cycle + 1) * w.cycle;
  for (int i = 0; i < frames; ++i) {
    const double t = i * dt, phase = 2 * kPi * (t - w.leftStrike) / w.cycle;
    const double a = yawAt(t) + 0.08 * std::sin(phase);  // pelvis swing
    const Vec2 left(-std::sin(yawAt(t)), std::cos(yawAt(t)));
    const Vec2 xy = pathAt(t) + 0.03 * std::sin(phase) * left;  // sway
    const Vec3 root(xy.x(), xy.y(), 0.9 + 0.02 * std::cos(2 * phase));
    const Quat q(Eigen::AngleAxisd(a, Vec3::UnitZ()));
    Clip::Frame f;
    f.translations = {root, q.conjugate() * (footAt(t, firstLeft, 1) - root),
                      q.conjugate() * (footAt(t, firstLeft + 0.5 * w.cycle, -1) - root)};
    f.rotations = {q, q.conjugate(), q.conjugate()};
    c.frames.push_back(f);
  }
  return c;
}

void expectSyntheticAnswers(const WalkSpec& w, const ClipAnalysis& a) {
  EXPECT_NEAR(a.v, w.v, 0.02 * w.v);
  EXPECT_NEAR(a.omega, w.omega, 0.02 * std::abs(w.omega) + 0.005);
  EXPECT_NEAR(a.cycle, w.cycle, 0.01 * w.cycle);
  EXPECT_LT(circularDistance(a.phase, w.leftStrike / w.cycle), 0.05);
  EXPECT_LT(circularDistance((a.leftStrike - w.leftStrike) / w.cycle, 0), 0.05);
  EXPECT_NEAR((a.rightStrike - a.leftStrike) / w.cycle, 0.5, 0.05);
  EXPECT_GE(a.leftStrike, a.steadyStart);
  EXPECT_LE(a.leftStrike, a.steadyStart + a.cycle + 1e-9);
  EXPECT_LT(circularDistance(gaitPhaseAt(a, a.leftStrike + 2 * a.cycle), 0), 1e-9);
  EXPECT_NEAR(gaitPhaseAt(a, a.leftStrike + 0.25 * a.cycle), 0.25, 1e-9);
}

}  // namespace

TEST(ClipAnalysis, FindsFeetByName) {
  struct Case {
    std::vector<std::string> names;
    int left, right;
  };
  const std::vector<Case> cases = {
      {{"pelvis", "lfemur", "lfoot", "ltoes", "rfemur", "rfoot", "rtoes"}, 2, 5},
      {{"Hips", "LeftUpLeg", "LeftToeBase", "LeftFoot", "RightUpLeg", "RightFoot"}, 3, 5},  // foot before toe
      {{"mixamorig:Hips", "mixamorig:LeftFoot", "mixamorig:RightFoot"}, 1, 2},
      {{"root", "L_Ankle", "R_Ankle"}, 1, 2},
      {{"root", "Foot.L", "Foot.R"}, 1, 2},
      {{"root", "foot_r", "foot_l"}, 2, 1},
      {{"root", "LToe", "RToe"}, 1, 2},  // toes only: used
      {{"root", "Left Foot", "Right Foot"}, 1, 2},
      {{"LowerBack", "lhand", "rhand", "foot1", "foot2"}, -1, -1},
  };
  for (const auto& c : cases) {
    const FootJoints f = findFeet(skeletonNamed(c.names));
    EXPECT_EQ(f.left, c.left) << c.names[1];
    EXPECT_EQ(f.right, c.right) << c.names[1];
  }
}

TEST(ClipAnalysis, SyntheticStraightAndTurningWalks) {
  for (const double omega : {0.0, 0.4, -0.4, 0.9}) {
    WalkSpec w;
    w.omega = omega;
    SCOPED_TRACE("omega " + std::to_string(omega));
    const ClipAnalysis a = analyzeClip(syntheticWalk(w));
    expectSyntheticAnswers(w, a);
    EXPECT_EQ(a.leftFoot, 1);
    EXPECT_EQ(a.rightFoot, 2);
  }
}

TEST(ClipAnalysis, FootContactsFollowTheStance) {
  // The synthetic feet are planted for 60 % of each cycle from their strikes, then swung.
  for (const double omega : {0.0, 0.9}) {
    WalkSpec w;
    w.omega = omega;
    SCOPED_TRACE("omega " + std::to_string(omega));
    const Clip clip = syntheticWalk(w);
    const ClipAnalysis a = analyzeClip(clip);
    const FootContacts fc = footContacts(clip, a);
    ASSERT_EQ(fc.left.size(), clip.frames.size());
    ASSERT_EQ(fc.right.size(), clip.frames.size());
    for (int foot = 0; foot < 2; ++foot) {
      const std::vector<bool>& c = foot == 0 ? fc.left : fc.right;
      const double strike = foot == 0 ? a.leftStrike : a.rightStrike;
      const double on = double(std::count(c.begin(), c.end(), true)) / double(c.size());
      EXPECT_NEAR(on, 0.6, 0.08);
      // Mid stance is in contact, mid swing is not, every cycle.
      for (double t = strike; t + w.cycle < w.duration; t += w.cycle) {
        EXPECT_TRUE(c[size_t(std::lround((t + 0.3 * w.cycle) / clip.frameTime))]) << "t " << t;
        EXPECT_FALSE(c[size_t(std::lround((t + 0.8 * w.cycle) / clip.frameTime))]) << "t " << t;
      }
    }
  }
  ClipAnalysis none;
  EXPECT_THROW(footContacts(syntheticWalk({}), none), Error);
}

TEST(ClipAnalysis, StartAndStopAreTrimmed) {
  WalkSpec w;
  w.v = 1.5;
  w.cycle = 0.95;
  w.omega = 0.3;
  w.duration = 7;
  w.startup = 1.2;
  w.stop = 1.2;
  w.leftStrike = 0.7;
  const Clip clip = syntheticWalk(w);
  const ClipAnalysis a = analyzeClip(clip);
  expectSyntheticAnswers(w, a);
  EXPECT_GT(a.steadyStart, 0.3);
  EXPECT_LT(a.steadyEnd, clip.duration() - 0.3);
  const double strides = (a.steadyEnd - a.steadyStart) / a.cycle;
  EXPECT_NEAR(strides, std::round(strides), 1e-6);
  EXPECT_GE(strides, 4);
}

TEST(ClipAnalysis, FootOverrideAndErrors) {
  WalkSpec w;
  w.left = "pie_izquierdo";
  w.right = "pie_derecho";
  const Clip clip = syntheticWalk(w);
  EXPECT_THROW(analyzeClip(clip), Error);  // names say nothing
  ClipAnalysisOptions opt;
  opt.leftFoot = "pie_izquierdo";
  opt.rightFoot = "pie_derecho";
  expectSyntheticAnswers(w, analyzeClip(clip, opt));
  opt.rightFoot = "pie_tercero";
  EXPECT_THROW(analyzeClip(clip, opt), Error);

  // Standing still, too short: refused, not answered with nonsense.
  WalkSpec still;
  still.v = 1e-4;
  EXPECT_THROW(analyzeClip(syntheticWalk(still)), Error);
  Clip brief = syntheticWalk(WalkSpec{});
  brief.frames.resize(25);
  EXPECT_THROW(analyzeClip(brief), Error);
  try {
    analyzeClip(brief);
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "synthetic");
  }
}

namespace {

enum class Turn { Straight, Left, Right };

struct CmuClip {
  const char* file;
  Turn turn;
};

const CmuClip kCmu[] = {
    {"cmu_16_11_walk_veer_left.bvh", Turn::Left},       {"cmu_16_13_walk_veer_right.bvh", Turn::Right},
    {"cmu_16_15_walk.bvh", Turn::Straight},             {"cmu_16_17_walk_turn_left_90.bvh", Turn::Left},
    {"cmu_16_19_walk_turn_right_90.bvh", Turn::Right},  {"cmu_16_21_walk_fast.bvh", Turn::Straight},
    {"cmu_16_23_walk_fast_veer_left.bvh", Turn::Left},  {"cmu_16_25_walk_fast_veer_right.bvh", Turn::Right},
    {"cmu_16_27_walk_fast_turn_left_90.bvh", Turn::Left}, {"cmu_16_29_walk_fast_turn_right_90.bvh", Turn::Right},
    {"cmu_16_34_slow_walk_stop.bvh", Turn::Straight},   {"cmu_16_47_walk.bvh", Turn::Straight},
};

// Linear interpolation of per-frame samples at time t.
template <class T>
T at(const std::vector<T>& x, double dt, double t) {
  const double s = std::clamp(t / dt, 0.0, double(x.size() - 1));
  const size_t i = std::min(size_t(s), x.size() - 2);
  return T((1 - (s - double(i))) * x[i] + (s - double(i)) * x[i + 1]);
}

}  // namespace

// The independent values: v from the chords of successive steps (half strides), which skip the sway; omega
// from the mean direction of the per-frame root displacements around each end of the steady part, and from the
// pelvis's own yaw; the cycle from the intervals between foot-lowering events.
TEST(ClipAnalysis, CmuWalkingClips) {
  if (!haveSharedData()) GTEST_SKIP() << "no " << kShared << "/data";
  std::printf("%-40s %7s %8s %7s %6s %7s %12s\n", "clip", "v m/s", "w rad/s", "w deg/s", "T s", "phase", "steady s");
  for (const CmuClip& cc : kCmu) {
    SCOPED_TRACE(cc.file);
    const Clip clip = readBvh(kMocap + "/" + cc.file);
    const ClipAnalysis a = analyzeClip(clip);
    const double dt = clip.frameTime, t0 = a.steadyStart, t1 = a.steadyEnd, T = a.cycle, D = t1 - t0;
    std::printf("%-40s %7.3f %+8.3f %+7.1f %6.3f %7.2f %5.2f-%5.2f\n", cc.file, a.v, a.omega, a.omega * 180 / kPi,
                a.cycle, a.phase, t0, t1);
    EXPECT_EQ(clip.skeleton.joints[size_t(a.leftFoot)].name, "lfoot");
    EXPECT_EQ(clip.skeleton.joints[size_t(a.rightFoot)].name, "rfoot");

    // Steady part: inside the clip, whole strides, at least one.
    EXPECT_GE(t0, 0);
    EXPECT_LE(t1, clip.duration() + 1e-9);
    EXPECT_GE(D, T - 1e-9);
    EXPECT_NEAR(D / T, std::round(D / T), 1e-6);

    std::vector<Vec2> root;
    std::vector<double> yaw;  // pelvis, unwrapped
    for (const auto& f : clip.frames) {
      root.push_back(f.root().head<2>());
      const Vec3 x = f.rotations[0] * Vec3::UnitX();
      const double y = std::atan2(x.y(), x.x());
      yaw.push_back(yaw.empty() ? y : yaw.back() + std::remainder(y - yaw.back(), 2 * kPi));
    }

    // v: step chords.
    const int steps = int(std::round(D / (0.5 * T)));
    double length = 0;
    for (int k = 0; k < steps; ++k) length += (at(root, dt, t0 + (k + 1) * 0.5 * T) - at(root, dt, t0 + k * 0.5 * T)).norm();
    const double vTest = length / D;
    EXPECT_NEAR(a.v, vTest, 0.05 * vTest);
    EXPECT_GT(a.v, 0.75);
    EXPECT_LT(a.v, 1.9);

    // omega from the path: mean direction of six per-frame displacements around a time, unwrapped frame by frame.
    auto heading = [&](double t) {
      Vec2 sum = Vec2::Zero();
      for (int k = -3; k < 3; ++k) sum += at(root, dt, t + (k + 1) * dt) - at(root, dt, t + k * dt);
      return std::atan2(sum.y(), sum.x());
    };
    double turn = 0, prev = heading(t0);
    const int n = int(std::ceil(D / dt));
    for (int k = 1; k <= n; ++k) {
      const double hk = heading(t0 + k * D / n);
      turn += std::remainder(hk - prev, 2 * kPi);
      prev = hk;
    }
    const double wPath = turn / D;
    const double wPelvis = (at(yaw, dt, t1) - at(yaw, dt, t0)) / D;
    switch (cc.turn) {
      case Turn::Straight:
        EXPECT_LT(std::abs(a.omega), 0.1);
        EXPECT_NEAR(a.omega, wPath, 0.02);
        EXPECT_LT(std::abs(wPelvis), 0.1);
        break;
      case Turn::Left:
      case Turn::Right:
        EXPECT_GT(a.omega * (cc.turn == Turn::Left ? 1 : -1), 0.1);
        EXPECT_NEAR(a.omega, wPath, 0.05 * std::abs(wPath));
        // The pelvis leads the path in a turn, so it only roughly agrees.
        EXPECT_NEAR(a.omega, wPelvis, 0.2 * std::abs(wPelvis));
        break;
    }

    // Cycle: plausible, and close to the mean interval between the moments each foot comes down to the floor.
    EXPECT_GT(T, 0.85);
    EXPECT_LT(T, 1.3);
    std::vector<double> intervals;
    std::vector<double> lowestQuarter(2);
    for (int side = 0; side < 2; ++side) {
      const int foot = side == 0 ? a.leftFoot : a.rightFoot;
      std::vector<double> z;
      for (const auto& f : clip.frames) z.push_back(forwardKinematics(clip.skeleton, f)[size_t(foot)].translation().z());
      const double lo = *std::min_element(z.begin(), z.end()), hi = *std::max_element(z.begin(), z.end());
      const double level = lo + 0.25 * (hi - lo);
      std::vector<double> down;
      for (size_t i = 1; i < z.size(); ++i)
        if (z[i - 1] >= level && z[i] < level) down.push_back((double(i - 1) + (z[i - 1] - level) / (z[i - 1] - z[i])) * dt);
      for (size_t k = 1; k < down.size(); ++k) intervals.push_back(down[k] - down[k - 1]);
      // The heel strike found by the analysis is when this foot is low.
      const double strike = side == 0 ? a.leftStrike : a.rightStrike;
      EXPECT_LT(at(z, dt, strike), lo + 0.35 * (hi - lo)) << "side " << side;
    }
    ASSERT_GE(intervals.size(), 2u);
    double mean = 0;
    for (double x : intervals) mean += x;
    mean /= double(intervals.size());
    EXPECT_NEAR(T, mean, 0.07 * mean);

    // Phase: left strike in the first steady stride, right strike half a stride later.
    EXPECT_GE(a.leftStrike, t0 - 1e-9);
    EXPECT_LE(a.leftStrike, t0 + T + 1e-9);
    EXPECT_NEAR((a.rightStrike - a.leftStrike) / T, 0.5, 0.1);
    EXPECT_NEAR(a.phase, a.leftStrike / T - std::floor(a.leftStrike / T), 1e-9);
  }
}
