// Foot skating per stance on synthetic feet with known answers, and on the built-in clips played as they are.
#include "animation/foot_skating.hpp"
#include "animation/generate_animation.hpp"
#include "core/error.hpp"

#include <gtest/gtest.h>

using namespace porter;
using namespace porter::animation;

namespace {

const std::string kData = PORTER_DATA_DIR;

// A foot of `n` frames: heel at (x, 0, z), toe 20 cm ahead, both planted (z = 0) and in contact.
FootTrack still(int n, double x = 0.3) {
  FootTrack f;
  for (int k = 0; k < n; ++k) {
    f.points.push_back({Vec3(x, 0.1, 0), Vec3(x + 0.2, 0.1, 0)});
    f.contact.push_back(true);
  }
  return f;
}

}  // namespace

TEST(FootSkating, APlantedFootThatStaysPutSkatesNothing) {
  const std::vector<double> s = stanceSkates(still(20));
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0], 0.0);
}

TEST(FootSkating, AFootSlidingThreeCentimetresDuringItsStanceSkatesThem) {
  FootTrack f = still(30);
  for (int k = 10; k < 30; ++k)
    for (Vec3& p : f.points[size_t(k)]) p += Vec3(0.03 * std::min(k - 10, 10) / 10.0 * 0.6, 0.03 * std::min(k - 10, 10) / 10.0 * 0.8, 0);
  const std::vector<double> s = stanceSkates(f);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_NEAR(s[0], 0.03, 1e-12);
  // The toe on the floor, the heel lifted: the toe's travel counts.
  for (int k = 0; k < 30; ++k) f.points[size_t(k)][0].z() = 0.05;
  ASSERT_EQ(stanceSkates(f).size(), 1u);
  EXPECT_NEAR(stanceSkates(f)[0], 0.03, 1e-12);
}

TEST(FootSkating, ALiftedFootIsNotInStance) {
  // Sliding 30 cm in the air: no stance.
  FootTrack f = still(20);
  for (int k = 0; k < 20; ++k)
    for (Vec3& p : f.points[size_t(k)]) p += Vec3(0.015 * k, 0, 0.03);
  EXPECT_TRUE(stanceSkates(f).empty());
  // On the floor but swinging by its clip: no stance either.
  FootTrack g = still(20);
  for (int k = 0; k < 20; ++k) {
    for (Vec3& p : g.points[size_t(k)]) p.x() += 0.015 * k;
    g.contact[size_t(k)] = false;
  }
  EXPECT_TRUE(stanceSkates(g).empty());
}

TEST(FootSkating, StancesAreSplitByALiftAndMeasuredAboveTheFloor) {
  // Down 10 frames, up 5 (moving 10 cm), down 10 frames sliding 1 cm; the floor at 0.5 m.
  FootTrack f = still(25);
  f.floor = 0.5;
  for (int k = 0; k < 25; ++k) {
    const double z = k >= 10 && k < 15 ? 0.53 : 0.51;
    const double x = k < 10 ? 0 : k < 15 ? 0.02 * (k - 9) : 0.1 + 0.001 * (k - 15);
    for (Vec3& p : f.points[size_t(k)]) p += Vec3(x, 0, z);
  }
  const std::vector<double> s = stanceSkates(f);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_NEAR(s[0], 0.0, 1e-12);
  EXPECT_NEAR(s[1], 0.009, 1e-12);
  // A frame alone travels nowhere: not a stance.
  FootTrack one = still(3);
  one.contact = {true, false, true};
  EXPECT_TRUE(stanceSkates(one).empty());
  one.contact.pop_back();
  EXPECT_THROW(stanceSkates(one), Error);
}

TEST(FootSkating, SummaryInterpolatesPercentiles) {
  std::vector<double> s;
  for (int i = 20; i >= 0; --i) s.push_back(0.01 * i);  // 0 .. 20 cm, unsorted
  const SkatingSummary a = summarizeSkates(s);
  EXPECT_EQ(a.stances, 21);
  EXPECT_NEAR(a.mean, 0.10, 1e-12);
  EXPECT_NEAR(a.median, 0.10, 1e-12);
  EXPECT_NEAR(a.p95, 0.19, 1e-12);
  EXPECT_NEAR(a.max, 0.20, 1e-12);
  const SkatingSummary b = summarizeSkates({0.01, 0.03});
  EXPECT_NEAR(b.median, 0.02, 1e-12);
  EXPECT_EQ(summarizeSkates({}).stances, 0);
}

TEST(FootSkating, TheBuiltInClipsPlayedAsTheyAre) {
  const Character c = loadCharacter(kData + "/characters/mannequin.json");
  const std::vector<Clip> library = loadLibrary(kData + "/motions");
  std::vector<Clip> stand, walk;
  for (const Clip& clip : library) {
    if (clip.name == "stand") stand.push_back(clip);
    if (clip.name == "walk_1.4") walk.push_back(clip);
  }
  ASSERT_EQ(stand.size(), 1u);
  ASSERT_EQ(walk.size(), 1u);
  // Standing: each foot one stance, nowhere to go.
  const std::vector<double> s = clipSkates(c, stand);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_LT(s[0] + s[1], 1e-6);
  // Three cycles of a walk: about three stances per foot, the planted feet of the gait model nearly still.
  const SkatingSummary w = summarizeSkates(clipSkates(c, walk));
  EXPECT_GE(w.stances, 5);
  EXPECT_LE(w.stances, 8);
  EXPECT_LT(w.median, 0.01);
  // A taller mannequin walks the library scaled: its feet travel as much farther.
  const Character tall = loadCharacter(kData + "/characters/mannequin.json", 2.1);
  const std::vector<double> a = clipSkates(c, walk), b = clipSkates(tall, walk);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(b[i], a[i] * 2.1 / 1.75, 1e-3 + 0.05 * a[i]);
}
