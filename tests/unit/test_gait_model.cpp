// The parametric gait model (built-in motion library, paper §3.2.2 / §6.1): the normative curves' shape, the
// cadence-speed relation, generated clips' measured (v, omega), planted feet, joint limits, the standing clip,
// and the committed data/motions files.
#include "animation/locomotion/locomotion_controller.hpp"
#include "animation/motion/clip_analysis.hpp"
#include "animation/motion/gait_model.hpp"
#include "animation/motion/retarget.hpp"
#include "core/error.hpp"
#include "core/kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

using namespace porter;
using namespace porter::animation;

namespace {

const std::string kData = PORTER_DATA_DIR;
constexpr double kDeg = kPi / 180;

const Character& mannequin() {
  static const Character c = loadCharacter(kData + "/characters/mannequin.json");
  return c;
}

GaitSpec spec(const std::string& name) {
  for (const GaitSpec& s : builtinGaitLibrary())
    if (s.name == name) return s;
  throw Error("no gait " + name);
}

// Local maxima of a periodic sampled curve: (phase, value).
std::vector<std::pair<double, double>> peaks(GaitCurve c) {
  std::vector<std::pair<double, double>> out;
  const int n = 200;
  for (int i = 0; i < n; ++i) {
    const double a = normativeAngle(c, (i - 1.0) / n), b = normativeAngle(c, double(i) / n),
                 d = normativeAngle(c, (i + 1.0) / n);
    if (b > a && b >= d) out.push_back({double(i) / n, b});
  }
  return out;
}

void expectMatches(const ClipAnalysis& a, const GaitSpec& s) {
  EXPECT_NEAR(a.v, s.v, 0.05 * s.v) << s.name;
  EXPECT_NEAR(a.omega, s.omega, std::max(0.05 * std::abs(s.omega), 0.02)) << s.name;
  EXPECT_NEAR(a.cycle, strideTimeAt(s.v), 0.05 * strideTimeAt(s.v)) << s.name;
}

}  // namespace

TEST(GaitModel, NormativeCurvesHaveTheTextbookShape) {
  // Knee: two flexion peaks, loading response (~15 %, 15-25 deg) and swing (~72 %, 55-70 deg).
  const auto knee = peaks(GaitCurve::KneeFlexion);
  ASSERT_EQ(knee.size(), 2u);
  EXPECT_NEAR(knee[0].first, 0.15, 0.05);
  EXPECT_GT(knee[0].second, 15 * kDeg);
  EXPECT_LT(knee[0].second, 25 * kDeg);
  EXPECT_NEAR(knee[1].first, 0.73, 0.05);
  EXPECT_GT(knee[1].second, 55 * kDeg);
  EXPECT_LT(knee[1].second, 70 * kDeg);
  // Hip: flexed ~30 deg at heel strike, extended before toe off, most flexed in late swing.
  EXPECT_NEAR(normativeAngle(GaitCurve::HipFlexion, 0), 30 * kDeg, 3 * kDeg);
  double hipMin = 1, hipMinAt = 0, ankleMin = 1, ankleMinAt = 0;
  for (int i = 0; i < 100; ++i) {
    const double p = i / 100.0;
    if (normativeAngle(GaitCurve::HipFlexion, p) < hipMin) hipMin = normativeAngle(GaitCurve::HipFlexion, hipMinAt = p);
    if (normativeAngle(GaitCurve::AnkleDorsiflexion, p) < ankleMin)
      ankleMin = normativeAngle(GaitCurve::AnkleDorsiflexion, ankleMinAt = p);
  }
  EXPECT_NEAR(hipMinAt, 0.53, 0.06);
  EXPECT_LT(hipMin, -5 * kDeg);
  // Ankle: push-off plantarflexion just after toe off, periodic.
  EXPECT_NEAR(ankleMinAt, 0.65, 0.05);
  EXPECT_LT(ankleMin, -12 * kDeg);
  EXPECT_NEAR(normativeAngle(GaitCurve::AnkleDorsiflexion, 1.25), normativeAngle(GaitCurve::AnkleDorsiflexion, 0.25), 1e-12);
}

TEST(GaitModel, CadenceGrowsWithSpeedAndStrideIsSpeedOverCadence) {
  EXPECT_NEAR(cadenceAt(1.2), 105, 4);
  double prevStride = 0;
  for (double v : {0.4, 0.8, 1.2, 1.6}) {
    const double stride = v * strideTimeAt(v);
    EXPECT_GT(stride, prevStride);
    EXPECT_NEAR(strideTimeAt(v), 120 / cadenceAt(v), 1e-12);
    prevStride = stride;
  }
  EXPECT_GT(stanceFractionAt(0.4), stanceFractionAt(1.4));
  EXPECT_NEAR(stanceFractionAt(1.35), 0.60, 0.005);
}

TEST(GaitModel, GeneratedWalksHaveTheRequestedVelocitiesPlantedFeetAndLegalAngles) {
  const Character& c = mannequin();
  for (const char* name : {"walk_0.4", "walk_1.4", "turn_left_45_1.0", "turn_right_90_0.6"}) {
    const GaitSpec s = spec(name);
    const GaitResult g = generateGait(c, s);
    ASSERT_GT(g.frames.size(), 60u) << name;
    EXPECT_NEAR(double(g.frames.size() - 1) * g.frameTime, s.cycles * strideTimeAt(s.v), g.frameTime) << name;
    const Clip clip = clipFromConfigurations(c.model, modelSkeleton(c.model, c.rest), g.frames, g.frameTime, name);
    expectMatches(analyzeClip(clip), s);
    // Planted: the generator's own measure and the controller's (heel or toe low and slow).
    EXPECT_LT(g.maxPlantDrift, 0.01) << name;
    const FootSliding fs = measureFootSliding(c.model, g.frames, g.frameTime);
    EXPECT_GE(fs.steps.size(), size_t(2 * s.cycles - 1)) << name;
    EXPECT_LT(fs.mean, 0.015) << name;
    EXPECT_LT(fs.max, 0.03) << name;
    EXPECT_GT(g.minToeClearance, 0.01) << name;
    for (const VecX& q : g.frames) ASSERT_TRUE(c.model.withinLimits(q, 1e-9)) << name;
    // The knee's two peaks per cycle show in the clip too: its range spans a straight and a bent knee.
    const Joint& knee = c.model.joint(c.model.jointIndex("l_knee"));
    double lo = 10, hi = -10;
    for (const VecX& q : g.frames) {
      lo = std::min(lo, q[knee.idxQ]);
      hi = std::max(hi, q[knee.idxQ]);
    }
    EXPECT_LT(lo, 10 * kDeg) << name;
    EXPECT_GT(hi, 45 * kDeg) << name;
  }
}

TEST(GaitModel, FeetStayOnTheFloorAndTheClipStartsAtTheOrigin) {
  const Character& c = mannequin();
  const GaitResult g = generateGait(c, spec("walk_0.8"));
  Data d(c.model);
  const int feet[4] = {c.model.frameIndex("l_heel"), c.model.frameIndex("l_toe"), c.model.frameIndex("r_heel"),
                       c.model.frameIndex("r_toe")};
  for (const VecX& q : g.frames) {
    forwardKinematics(c.model, d, q);
    double lowest = 1;
    for (int f : feet) lowest = std::min(lowest, framePose(c.model, d, f).translation().z());
    EXPECT_NEAR(lowest, 0, 0.003);  // some foot always carries the body, none goes through the floor
  }
  const VecX& q0 = g.frames.front();
  EXPECT_NEAR(q0[0], 0, 1e-9);
  EXPECT_NEAR(q0[1], 0, 1e-9);
}

TEST(GaitModel, StandingClipIsStillWithFlatFeet) {
  const Character& c = mannequin();
  const GaitResult g = generateGait(c, spec("stand"));
  ASSERT_GE(g.frames.size(), 2u);
  for (const VecX& q : g.frames) EXPECT_TRUE(q.isApprox(g.frames.front()));
  Data d(c.model);
  forwardKinematics(c.model, d, g.frames.front());
  for (const char* f : {"l_heel", "l_toe", "r_heel", "r_toe"})
    EXPECT_NEAR(framePose(c.model, d, c.model.frameIndex(f)).translation().z(), 0, 1e-9) << f;
}

TEST(GaitModel, RefusesSpecsOutOfRange) {
  GaitSpec s;
  s.v = 3;
  EXPECT_THROW(generateGait(mannequin(), s), Error);
  s.v = 1;
  s.cycles = 0;
  EXPECT_THROW(generateGait(mannequin(), s), Error);
  s.cycles = 2;
  s.omega = 4;
  EXPECT_THROW(generateGait(mannequin(), s), Error);
}

TEST(GaitModel, CommittedLibraryMatchesItsSpecs) {
  // data/motions/*.bvh as written by porter_make_motions: every built-in clip, read back and measured.
  const Character& c = mannequin();
  const ModelSkeleton sk = modelSkeleton(c.model, c.rest);
  for (const GaitSpec& s : builtinGaitLibrary()) {
    const std::string file = kData + "/motions/" + s.name + ".bvh";
    ASSERT_TRUE(std::filesystem::exists(file)) << file;
    const Clip clip = readBvh(file);
    const std::vector<VecX> qs = configurationsFromClip(c.model, sk, clip);
    for (const VecX& q : qs) ASSERT_TRUE(c.model.withinLimits(q, 1e-6)) << s.name;
    if (s.v < kMinWalkSpeed) continue;
    expectMatches(analyzeClip(clip), s);
    const FootSliding fs = measureFootSliding(c.model, qs, clip.frameTime);
    EXPECT_LT(fs.max, 0.03) << s.name;
  }
}
