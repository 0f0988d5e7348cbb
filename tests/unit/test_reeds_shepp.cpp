// Reeds–Shepp steering (paper §5.1): every word is solved exactly, the chosen path is the shortest
// candidate, and the distance behaves like a metric.
#include "planner/steering/reeds_shepp.hpp"

#include "core/error.hpp"
#include "core/math.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

using namespace porter;
using namespace porter::planner;

namespace {

constexpr double kExact = 1e-9;

// Integrates segments about their circle centres: a different formula from the library's chord form,
// so goals built with it check the solver rather than repeat it.
PlanarConfig integrate(PlanarConfig c, double r, const std::vector<RsSegment>& segs) {
  for (const RsSegment& s : segs) {
    const double th = c.theta;
    switch (s.type) {
      case SegmentType::Straight:
        c = {c.x + s.length * std::cos(th), c.y + s.length * std::sin(th), th};
        break;
      case SegmentType::Left: {
        const double cx = c.x - r * std::sin(th), cy = c.y + r * std::cos(th), th2 = th + s.length / r;
        c = {cx + r * std::sin(th2), cy - r * std::cos(th2), th2};
        break;
      }
      case SegmentType::Right: {
        const double cx = c.x + r * std::sin(th), cy = c.y - r * std::cos(th), th2 = th - s.length / r;
        c = {cx - r * std::sin(th2), cy + r * std::cos(th2), th2};
        break;
      }
    }
  }
  return c;
}

double endError(const PlanarConfig& a, const PlanarConfig& b) {
  return std::max(std::hypot(a.x - b.x, a.y - b.y), std::abs(wrapAngle(a.theta - b.theta)));
}

PlanarConfig randomConfig(Rng& rng, double extent = 5) {
  return {rng.uniform(-extent, extent), rng.uniform(-extent, extent), rng.uniform(-kPi, kPi)};
}

double totalLength(const std::vector<RsSegment>& segs) {
  double sum = 0;
  for (const auto& s : segs) sum += std::abs(s.length);
  return sum;
}

// Random segment lengths (units of r) for a word, within the ranges where the closed-form solutions
// are unique, and honouring each family's constraints (equal middle arcs, pi/2 arcs).
std::vector<RsSegment> randomSegmentsFor(const std::string& word, double r, Rng& rng) {
  const int n = static_cast<int>(word.size() / 2);
  std::vector<RsSegment> segs(n);
  std::vector<double> mag(n);
  int straight = -1;
  for (int i = 0; i < n; ++i) {
    segs[i].type = static_cast<SegmentType>(word[2 * i]);
    if (segs[i].type == SegmentType::Straight) straight = i, mag[i] = rng.uniform(0.3, 2.0);
    else mag[i] = rng.uniform(0.2, 1.2);
  }
  const auto sign = [&](int i) { return word[2 * i + 1] == '-' ? -1.0 : 1.0; };
  if (n == 3 && straight < 0) mag[1] = rng.uniform(0.3, 2.5);  // middle arc of CCC, up to pi
  if (n == 4 && straight < 0) {
    // CC|CC: middle arcs of equal length u <= pi/3; C|CC|C: u <= pi/2.
    const double u = sign(0) == sign(1) ? rng.uniform(0.2, 0.9) : rng.uniform(0.2, 1.4);
    mag[1] = mag[2] = u;
  }
  if (n == 4 && straight == 2) mag[1] = kPi / 2;  // C|C(pi/2)SC
  if (n == 4 && straight == 1) mag[2] = kPi / 2;  // CSC(pi/2)|C
  if (n == 5) mag[1] = mag[3] = kPi / 2;          // C|C(pi/2)SC(pi/2)|C
  for (int i = 0; i < n; ++i) segs[i].length = sign(i) * mag[i] * r;
  return segs;
}

}  // namespace

TEST(ReedsShepp, WordTableHas48DistinctWords) {
  const auto& words = reedsSheppWords();
  EXPECT_EQ(std::set<std::string>(words.begin(), words.end()).size(), 48u);
}

// For each of the 48 words: drive a random instance of it, then the candidate of that word must
// reappear with the same length and reach the goal exactly, and the optimum must be no longer.
TEST(ReedsShepp, EveryWordIsSolvedExactly) {
  Rng rng(48);
  for (const std::string& word : reedsSheppWords()) {
    for (int trial = 0; trial < 20; ++trial) {
      SCOPED_TRACE(word + " trial " + std::to_string(trial));
      const double r = rng.uniform(0.3, 2.0);
      const PlanarConfig a = randomConfig(rng);
      const auto segs = randomSegmentsFor(word, r, rng);
      const PlanarConfig b = integrate(a, r, segs);
      const double driven = totalLength(segs);

      bool sameWord = false, sameLength = false;
      for (const ReedsSheppPath& c : reedsSheppCandidates(a, b, r)) {
        if (c.word() != word) continue;
        sameWord = true;
        EXPECT_LT(endError(c.end(), b), kExact);
        EXPECT_LT(endError(c.start(), a), kExact);
        if (std::abs(c.length() - driven) < kExact) sameLength = true;
      }
      EXPECT_TRUE(sameWord);
      EXPECT_TRUE(sameLength);
      EXPECT_LE(reedsShepp(a, b, r).length(), driven + kExact);
    }
  }
}

TEST(ReedsShepp, CandidatesUseOnlyTheTableWords) {
  const auto& table = reedsSheppWords();
  const std::set<std::string> words(table.begin(), table.end());
  Rng rng(7);
  for (int i = 0; i < 200; ++i) {
    const PlanarConfig a = randomConfig(rng), b = randomConfig(rng);
    for (const auto& c : reedsSheppCandidates(a, b, 1.0)) EXPECT_TRUE(words.count(c.word())) << c.word();
  }
}

TEST(ReedsShepp, ChosenPathIsTheShortestCandidateAndReachesTheGoal) {
  Rng rng(1000);
  for (int i = 0; i < 1000; ++i) {
    const double r = rng.uniform(0.25, 2.0);
    const PlanarConfig a = randomConfig(rng), b = randomConfig(rng);
    const ReedsSheppPath p = reedsShepp(a, b, r);
    ASSERT_LT(endError(p.start(), a), kExact);
    ASSERT_LT(endError(p.end(), b), kExact) << "query " << i << " word " << p.word();
    const auto candidates = reedsSheppCandidates(a, b, r);
    ASSERT_FALSE(candidates.empty());
    double shortest = candidates.front().length();
    for (const auto& c : candidates) {
      ASSERT_LT(endError(c.end(), b), kExact) << c.word();
      shortest = std::min(shortest, c.length());
    }
    EXPECT_DOUBLE_EQ(p.length(), shortest);
    EXPECT_NEAR(reedsSheppDistance(a, b, r), p.length(), 1e-12 * (1 + p.length()));
  }
}

// Any path the car can drive is at least as long as the optimum; short random sequences of arcs and
// straights probe for a missing or wrong word.
TEST(ReedsShepp, NoDrivenPathIsShorter) {
  Rng rng(5);
  const SegmentType types[] = {SegmentType::Left, SegmentType::Straight, SegmentType::Right};
  for (int i = 0; i < 3000; ++i) {
    const double r = rng.uniform(0.5, 1.5);
    const PlanarConfig a = randomConfig(rng);
    std::vector<RsSegment> segs(rng.uniformInt(1, 5));
    for (auto& s : segs) s = {types[rng.uniformInt(0, 2)], rng.uniform(-3.0, 3.0) * r};
    const PlanarConfig b = integrate(a, r, segs);
    EXPECT_LE(reedsSheppDistance(a, b, r), totalLength(segs) + kExact);
  }
}

TEST(ReedsShepp, LowerBounds) {
  Rng rng(11);
  for (int i = 0; i < 1000; ++i) {
    const double r = rng.uniform(0.25, 2.0);
    const PlanarConfig a = randomConfig(rng), b = randomConfig(rng);
    const double d = reedsSheppDistance(a, b, r);
    EXPECT_GE(d + kExact, std::hypot(b.x - a.x, b.y - a.y));
    // The heading turns at most 1/r per metre.
    EXPECT_GE(d + kExact, r * std::abs(wrapAngle(b.theta - a.theta)));
  }
}

TEST(ReedsShepp, Symmetric) {
  Rng rng(2);
  for (int i = 0; i < 1000; ++i) {
    const double r = rng.uniform(0.25, 2.0);
    const PlanarConfig a = randomConfig(rng), b = randomConfig(rng);
    EXPECT_NEAR(reedsSheppDistance(a, b, r), reedsSheppDistance(b, a, r), kExact);
  }
}

TEST(ReedsShepp, TriangleInequality) {
  Rng rng(3);
  for (int i = 0; i < 1000; ++i) {
    const double r = rng.uniform(0.25, 2.0);
    // A small extent makes the turning constraints, not the distances, dominate.
    const double extent = i % 2 ? 5.0 : 1.0;
    const PlanarConfig a = randomConfig(rng, extent), b = randomConfig(rng, extent), c = randomConfig(rng, extent);
    EXPECT_LE(reedsSheppDistance(a, c, r), reedsSheppDistance(a, b, r) + reedsSheppDistance(b, c, r) + kExact);
  }
}

TEST(ReedsShepp, ScalesWithRadius) {
  Rng rng(4);
  for (int i = 0; i < 300; ++i) {
    const PlanarConfig a = randomConfig(rng), b = randomConfig(rng);
    const double k = rng.uniform(0.1, 10.0);
    const PlanarConfig ak{k * a.x, k * a.y, a.theta}, bk{k * b.x, k * b.y, b.theta};
    const double d = reedsSheppDistance(a, b, 1.0);
    EXPECT_NEAR(reedsSheppDistance(ak, bk, k), k * d, 1e-9 * k * (1 + d));
  }
}

TEST(ReedsShepp, HandComputedCases) {
  for (double r : {0.5, 1.0, 2.0}) {
    SCOPED_TRACE("r = " + std::to_string(r));
    EXPECT_NEAR(reedsShepp({0, 0, 0}, {0, 0, 0}, r).length(), 0, kExact);

    const ReedsSheppPath ahead = reedsShepp({0, 0, 0}, {3, 0, 0}, r);
    EXPECT_NEAR(ahead.length(), 3, kExact);
    EXPECT_TRUE(ahead.forwardAt(1.5));
    const ReedsSheppPath behind = reedsShepp({0, 0, 0}, {-3, 0, 0}, r);
    EXPECT_NEAR(behind.length(), 3, kExact);
    EXPECT_FALSE(behind.forwardAt(1.5));
    // A straight line from a rotated start.
    const double th = 0.7;
    EXPECT_NEAR(reedsShepp({1, 2, th}, {1 + 2 * std::cos(th), 2 + 2 * std::sin(th), th}, r).length(), 2, kExact);

    // Quarter circles left and right, forwards and backwards: r pi / 2.
    EXPECT_NEAR(reedsShepp({0, 0, 0}, {r, r, kPi / 2}, r).length(), r * kPi / 2, kExact);
    EXPECT_NEAR(reedsShepp({0, 0, 0}, {r, -r, -kPi / 2}, r).length(), r * kPi / 2, kExact);
    EXPECT_NEAR(reedsShepp({0, 0, 0}, {-r, r, -kPi / 2}, r).length(), r * kPi / 2, kExact);
    // Half circle: r pi.
    EXPECT_NEAR(reedsShepp({0, 0, 0}, {0, 2 * r, kPi}, r).length(), r * kPi, kExact);
    // Turning round on the spot: the heading needs r pi of arc, and the three-arc turn
    // L+(pi/3) R-(pi/3) L+(pi/3) achieves it.
    const ReedsSheppPath turn = reedsShepp({0, 0, 0}, {0, 0, kPi}, r);
    EXPECT_NEAR(turn.length(), r * kPi, kExact);
    EXPECT_EQ(turn.cusps(), 2);
  }
}

TEST(ReedsShepp, EvaluationIsAContinuousUnitSpeedCurve) {
  Rng rng(6);
  for (int i = 0; i < 100; ++i) {
    const double r = rng.uniform(0.25, 2.0);
    const ReedsSheppPath p = reedsShepp(randomConfig(rng), randomConfig(rng), r);
    const int steps = 500;
    const double h = p.length() / steps;
    for (int k = 0; k < steps; ++k) {
      const double s = k * h;
      const PlanarConfig c0 = p.eval(s), c1 = p.eval(s + h);
      // An arc's chord is never longer than the arc.
      EXPECT_LE(std::hypot(c1.x - c0.x, c1.y - c0.y), h + 1e-12);
      // Motion along +-heading as forwardAt says, and heading changing at the stated curvature.
      const double e = 1e-6, sm = s + h / 2;
      const PlanarConfig m0 = p.eval(sm - e), m1 = p.eval(sm + e);
      const double along = ((m1.x - m0.x) * std::cos(m0.theta) + (m1.y - m0.y) * std::sin(m0.theta)) / (2 * e);
      EXPECT_NEAR(along, p.forwardAt(sm) ? 1.0 : -1.0, 1e-5);
      EXPECT_NEAR(wrapAngle(m1.theta - m0.theta) / (2 * e), p.curvature(sm), 1e-5);
    }
  }
}

TEST(ReedsShepp, ReversedPathDrivesBack) {
  Rng rng(8);
  for (int i = 0; i < 100; ++i) {
    const PlanarConfig a = randomConfig(rng), b = randomConfig(rng);
    const ReedsSheppPath p = reedsShepp(a, b, 1.0);
    const ReedsSheppPath q = p.reversedPath();
    EXPECT_LT(endError(q.start(), b), kExact);
    EXPECT_LT(endError(q.end(), a), kExact);
    EXPECT_DOUBLE_EQ(q.length(), p.length());
    const double s = rng.uniform(0, p.length());
    EXPECT_LT(endError(q.eval(s), p.eval(p.length() - s)), kExact);
    const auto viaBase = p.reversed();
    EXPECT_LT(endError(viaBase->end(), a), kExact);
  }
}

TEST(ReedsShepp, RefusesBadInput) {
  EXPECT_THROW(reedsShepp({0, 0, 0}, {1, 0, 0}, 0.0), porter::Error);
  EXPECT_THROW(reedsShepp({0, 0, 0}, {1, 0, 0}, -1.0), porter::Error);
  EXPECT_THROW(reedsShepp({0, 0, 0}, {NAN, 0, 0}, 1.0), porter::Error);
  EXPECT_THROW(ReedsSheppSteering(0.0), porter::Error);
}
