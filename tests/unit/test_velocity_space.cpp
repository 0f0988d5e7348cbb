// The velocity space (paper §3.2.2, Fig. 1): Delaunay triangulation of the clips' (v, omega), barycentric
// weights, projection of queries outside the hull, and libraries too small or too flat for triangles.
#include "animation/locomotion/velocity_space.hpp"
#include "core/error.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace porter;
using namespace porter::animation;

namespace {

// The velocity points of the built-in library (data/motions/README.md).
std::vector<VelocityPoint> libraryPoints() {
  return {{0, 0},         {0.4, 0},      {0.8, 0},      {1.1, 0},       {1.4, 0},        {0.4, 0.508}, {0.4, -0.508},
          {1.0, 0.641},   {1.0, -0.641}, {1.4, 0.730},  {1.4, -0.730},  {0.6, 1.105},    {0.6, -1.105}};
}

double sum(const BlendWeights& b) {
  double s = 0;
  for (int i = 0; i < b.count; ++i) s += b.weight[size_t(i)];
  return s;
}

Vec2 weighted(const VelocitySpace& s, const BlendWeights& b) {
  Vec2 p = Vec2::Zero();
  for (int i = 0; i < b.count; ++i)
    p += b.weight[size_t(i)] * Vec2(s.points()[size_t(b.clip[size_t(i)])].v, s.points()[size_t(b.clip[size_t(i)])].omega);
  return p;
}

// Inside the convex polygon of the library (its hull vertices, counter-clockwise).
bool insideLibraryHull(const Vec2& q) {
  const std::vector<Vec2> h = {{0, 0}, {0.6, -1.105}, {1.4, -0.730}, {1.4, 0.730}, {0.6, 1.105}};
  for (size_t i = 0; i < h.size(); ++i) {
    const Vec2 a = h[i], b = h[(i + 1) % h.size()];
    if ((b - a).x() * (q - a).y() - (b - a).y() * (q - a).x() < -1e-9) return false;
  }
  return true;
}

}  // namespace

TEST(VelocitySpace, TriangulatesTheLibrary) {
  const VelocitySpace s(libraryPoints());
  EXPECT_FALSE(s.degenerate());
  // A planar triangulation of n points with h on the hull has 2n - h - 2 triangles (collinear hull points
  // count: (1.4, 0) sits on the hull edge between (1.4, +-0.73)).
  EXPECT_EQ(s.triangles().size(), size_t(2 * 13 - 6 - 2));
  EXPECT_EQ(s.hullEdges().size(), 6u);
}

TEST(VelocitySpace, WeightsInsideAreBarycentric) {
  const VelocitySpace s(libraryPoints());
  Rng rng(7);
  int inside = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec2 q(rng.uniform(-0.1, 1.5), rng.uniform(-1.2, 1.2));
    const BlendWeights b = s.locate(q.x(), q.y());
    EXPECT_NEAR(sum(b), 1, 1e-12);
    for (int k = 0; k < b.count; ++k) EXPECT_GE(b.weight[size_t(k)], 0);
    if (!insideLibraryHull(q)) {
      EXPECT_TRUE(b.outside) << q.transpose();
      continue;
    }
    ++inside;
    EXPECT_FALSE(b.outside) << q.transpose();
    EXPECT_EQ(b.count, 3);
    EXPECT_NEAR((weighted(s, b) - q).norm(), 0, 1e-9) << q.transpose();
    EXPECT_EQ(b.distance, 0);
  }
  EXPECT_GT(inside, 500);
}

TEST(VelocitySpace, QueryAtAClipGivesThatClip) {
  const VelocitySpace s(libraryPoints());
  for (int i = 0; i < s.size(); ++i) {
    const BlendWeights b = s.locate(s.points()[size_t(i)].v, s.points()[size_t(i)].omega);
    EXPECT_FALSE(b.outside);
    double w = 0;
    for (int k = 0; k < b.count; ++k)
      if (b.clip[size_t(k)] == i) w += b.weight[size_t(k)];
    EXPECT_NEAR(w, 1, 1e-9) << "clip " << i;
  }
}

TEST(VelocitySpace, OutsideIsFlaggedAndProjectedOntoTheHull) {
  const VelocitySpace s(libraryPoints());
  // Faster than every clip, straight: projected onto the edge v = 1.4.
  BlendWeights b = s.locate(2.0, 0.1);
  EXPECT_TRUE(b.outside);
  EXPECT_NEAR(b.distance, 0.6, 1e-9);
  EXPECT_NEAR(b.used.v, 1.4, 1e-9);
  EXPECT_NEAR(b.used.omega, 0.1, 1e-9);
  EXPECT_NEAR((weighted(s, b) - Vec2(1.4, 0.1)).norm(), 0, 1e-9);
  // Walking backwards: the nearest hull point is the standing clip.
  b = s.locate(-0.5, 0.0);
  EXPECT_TRUE(b.outside);
  EXPECT_NEAR(b.distance, 0.5, 1e-9);
  EXPECT_NEAR(b.used.v, 0, 1e-12);
  // Turning on the spot: projected onto the edge from standing to the sharp turn.
  b = s.locate(0.0, 0.8);
  EXPECT_TRUE(b.outside);
  const Vec2 a(0, 0), c(0.6, 1.105), q(0, 0.8);
  const double t = (q - a).dot(c - a) / (c - a).squaredNorm();
  EXPECT_NEAR(b.distance, (a + t * (c - a) - q).norm(), 1e-9);
  EXPECT_NEAR(sum(b), 1, 1e-12);
}

TEST(VelocitySpace, OmegaScaleChangesTheMetricNotTheWeightsInside) {
  VelocitySpaceOptions o;
  o.omegaScale = 0.5;
  const VelocitySpace a(libraryPoints()), b(libraryPoints(), o);
  const BlendWeights wa = a.locate(0.9, 0.2), wb = b.locate(0.9, 0.2);
  EXPECT_NEAR((weighted(a, wa) - weighted(b, wb)).norm(), 0, 1e-9);
  const VelocitySpace line({{0, 0}, {1, 0}}, o);
  EXPECT_NEAR(line.locate(0.5, 1).distance, 0.5, 1e-12);  // measured in the scaled plane
}

TEST(VelocitySpace, OneClip) {
  const VelocitySpace s({{1.0, 0.2}});
  EXPECT_TRUE(s.degenerate());
  BlendWeights b = s.locate(1.0, 0.2);
  EXPECT_FALSE(b.outside);
  EXPECT_EQ(b.count, 1);
  EXPECT_EQ(b.clip[0], 0);
  EXPECT_EQ(b.weight[0], 1);
  b = s.locate(0.0, 0.2);
  EXPECT_TRUE(b.outside);
  EXPECT_NEAR(b.distance, 1.0, 1e-12);
}

TEST(VelocitySpace, TwoClipsInterpolateAlongTheirSegment) {
  const VelocitySpace s({{0.8, 0}, {1.4, 0}});
  EXPECT_TRUE(s.degenerate());
  BlendWeights b = s.locate(1.2, 0);
  EXPECT_FALSE(b.outside);
  EXPECT_EQ(b.count, 2);
  EXPECT_NEAR((weighted(s, b) - Vec2(1.2, 0)).norm(), 0, 1e-12);
  b = s.locate(1.2, 0.3);
  EXPECT_TRUE(b.outside);
  EXPECT_NEAR(b.distance, 0.3, 1e-12);
  EXPECT_NEAR(weighted(s, b).x(), 1.2, 1e-12);
  b = s.locate(2.0, 0);
  EXPECT_TRUE(b.outside);
  EXPECT_NEAR(weighted(s, b).x(), 1.4, 1e-12);
}

TEST(VelocitySpace, CollinearAndDuplicateClips) {
  // Straight walks only (the paper's library without its turns), given out of order and one twice.
  const VelocitySpace s({{1.4, 0}, {0.4, 0}, {0.8, 0}, {0.8, 0}, {0, 0}});
  EXPECT_TRUE(s.degenerate());
  EXPECT_EQ(s.hullEdges().size(), 3u);
  for (double v : {0.0, 0.2, 0.6, 0.8, 1.0, 1.4}) {
    const BlendWeights b = s.locate(v, 0);
    EXPECT_FALSE(b.outside) << v;
    EXPECT_NEAR(weighted(s, b).x(), v, 1e-12);
    EXPECT_NEAR(sum(b), 1, 1e-12);
  }
  EXPECT_TRUE(s.locate(1.0, 0.5).outside);
}

TEST(VelocitySpace, CocircularClipsAreTriangulated) {
  // Four points on a circle lift onto one plane of the Delaunay paraboloid; the library must still triangulate.
  const VelocitySpace s({{1, 0}, {0, 1}, {-1, 0}, {0, -1}});
  EXPECT_FALSE(s.degenerate());
  EXPECT_EQ(s.triangles().size(), 2u);
  const BlendWeights b = s.locate(0.1, 0.2);
  EXPECT_FALSE(b.outside);
  EXPECT_NEAR((weighted(s, b) - Vec2(0.1, 0.2)).norm(), 0, 1e-12);
}

TEST(VelocitySpace, RefusesBadInput) {
  EXPECT_THROW(VelocitySpace({}), Error);
  EXPECT_THROW(VelocitySpace({{std::nan(""), 0}}), Error);
}
