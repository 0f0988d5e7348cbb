#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "core/error.hpp"
#include "core/primitives.hpp"

using namespace porter;

namespace {

/// Directed edges after welding equal positions: a closed, consistently wound surface uses each once, and its
/// reverse once.
bool closedAndConsistent(const TriangleMesh& m) {
  std::map<std::array<double, 3>, int> weld;
  std::vector<int> id;
  for (const Vec3& v : m.vertices) {
    const std::array<double, 3> key{std::round(v.x() * 1e9), std::round(v.y() * 1e9), std::round(v.z() * 1e9)};
    id.push_back(weld.emplace(key, int(weld.size())).first->second);
  }
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) ++edges[{id[t[k]], id[t[(k + 1) % 3]]}];
  for (const auto& [e, n] : edges) {
    if (n != 1) return false;
    const auto back = edges.find({e.second, e.first});
    if (back == edges.end() || back->second != 1) return false;
  }
  return true;
}

/// Signed volume (divergence theorem): positive when the triangles face outwards.
double volume(const TriangleMesh& m) {
  double v = 0;
  for (const auto& t : m.triangles)
    v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]]));
  return v / 6;
}

/// Every triangle of a convex mesh centred at the origin faces away from it.
bool facesOutward(const TriangleMesh& m) {
  for (const auto& t : m.triangles) {
    const Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    const Vec3 n = (b - a).cross(c - a);
    if (n.norm() < 1e-12) continue;
    if (n.dot((a + b + c) / 3) <= 0) return false;
  }
  return true;
}

}  // namespace

TEST(Primitives, BoxCountsAndVolume) {
  const TriangleMesh m = boxMesh(Vec3(0.5, 1, 1.5));
  EXPECT_EQ(m.polygonCount(), 12u);
  EXPECT_EQ(m.vertices.size(), 24u);
  EXPECT_TRUE(closedAndConsistent(m));
  EXPECT_TRUE(facesOutward(m));
  EXPECT_NEAR(volume(m), 1 * 2 * 3, 1e-12);
  const auto [lo, hi] = m.bounds();
  EXPECT_TRUE(lo.isApprox(Vec3(-0.5, -1, -1.5)));
  EXPECT_TRUE(hi.isApprox(Vec3(0.5, 1, 1.5)));
}

TEST(Primitives, CylinderCountsAndVolume) {
  for (int n : {3, 8, 24, 64}) {
    const TriangleMesh m = cylinderMesh(0.3, 2.0, n);
    EXPECT_EQ(m.polygonCount(), std::size_t(4 * n));
    EXPECT_EQ(m.vertices.size(), std::size_t(4 * n + 2));
    EXPECT_TRUE(closedAndConsistent(m));
    EXPECT_TRUE(facesOutward(m));
    // Inscribed n-gon prism.
    EXPECT_NEAR(volume(m), 0.5 * n * 0.09 * std::sin(2 * kPi / n) * 2.0, 1e-12);
    const auto [lo, hi] = m.bounds();
    EXPECT_NEAR(lo.z(), -1.0, 1e-12);
    EXPECT_NEAR(hi.z(), 1.0, 1e-12);
    EXPECT_NEAR(hi.x(), 0.3, 1e-12);
  }
}

TEST(Primitives, SphereCountsAndVolume) {
  for (auto [n, rings] : {std::pair{3, 2}, {8, 4}, {24, 12}, {64, 32}}) {
    const TriangleMesh m = sphereMesh(0.5, n, rings);
    EXPECT_EQ(m.polygonCount(), std::size_t(2 * n * (rings - 1)));
    EXPECT_EQ(m.vertices.size(), std::size_t(n * (rings - 1) + 2));
    EXPECT_TRUE(closedAndConsistent(m));
    EXPECT_TRUE(facesOutward(m));
    EXPECT_GT(volume(m), 0);
    for (const Vec3& v : m.vertices) EXPECT_NEAR(v.norm(), 0.5, 1e-12);
  }
  EXPECT_NEAR(volume(sphereMesh(0.5, 64, 32)), 4.0 / 3 * kPi * 0.125, 0.01 * 4.0 / 3 * kPi * 0.125);
}

TEST(Primitives, CapsuleCountsAndVolume) {
  for (auto [n, rings] : {std::pair{3, 1}, {8, 2}, {16, 4}, {48, 12}}) {
    const TriangleMesh m = capsuleMesh(0.2, 1.0, n, rings);
    EXPECT_EQ(m.polygonCount(), std::size_t(4 * n * rings));
    EXPECT_EQ(m.vertices.size(), std::size_t(2 * n * rings + 2));
    EXPECT_TRUE(closedAndConsistent(m));
    EXPECT_TRUE(facesOutward(m));
    const auto [lo, hi] = m.bounds();
    EXPECT_NEAR(lo.z(), -0.7, 1e-12);
    EXPECT_NEAR(hi.z(), 0.7, 1e-12);
  }
  const double exact = kPi * 0.04 * 1.0 + 4.0 / 3 * kPi * 0.008;
  EXPECT_NEAR(volume(capsuleMesh(0.2, 1.0, 64, 16)), exact, 0.01 * exact);
}

TEST(Primitives, ConeCountsAndVolume) {
  const int n = 20;
  const TriangleMesh m = coneMesh(0.4, 1.2, n);
  EXPECT_EQ(m.polygonCount(), std::size_t(2 * n));
  EXPECT_EQ(m.vertices.size(), std::size_t(2 * n + 2));
  EXPECT_TRUE(closedAndConsistent(m));
  EXPECT_TRUE(facesOutward(m));
  EXPECT_NEAR(volume(m), 0.5 * n * 0.16 * std::sin(2 * kPi / n) * 1.2 / 3, 1e-12);
}

TEST(Primitives, TorusCountsAndVolume) {
  const TriangleMesh m = torusMesh(1.0, 0.25, 48, 16);
  EXPECT_EQ(m.polygonCount(), std::size_t(2 * 48 * 16));
  EXPECT_EQ(m.vertices.size(), std::size_t(48 * 16));
  EXPECT_TRUE(closedAndConsistent(m));
  const double exact = 2 * kPi * kPi * 1.0 * 0.0625;
  EXPECT_NEAR(volume(m), exact, 0.03 * exact);

  // A quarter torus (pipe elbow): open ends, one more ring; ends at +X and +Y.
  const TriangleMesh elbow = torusMesh(1.0, 0.25, 12, 16, kPi / 2);
  EXPECT_EQ(elbow.polygonCount(), std::size_t(2 * 12 * 16));
  EXPECT_EQ(elbow.vertices.size(), std::size_t(13 * 16));
  EXPECT_FALSE(closedAndConsistent(elbow));
  EXPECT_NEAR(elbow.vertices.front().x(), 1.25, 1e-12);
  EXPECT_NEAR(elbow.vertices[12 * 16].y(), 1.25, 1e-12);
  const auto [lo, hi] = elbow.bounds();
  EXPECT_NEAR(lo.x(), 0.0, 1e-9);
  EXPECT_NEAR(lo.y(), 0.0, 1e-9);
}

TEST(Primitives, TubeCountsAndVolume) {
  const int n = 24;
  const TriangleMesh m = tubeMesh(0.5, 0.4, 3.0, n);
  EXPECT_EQ(m.polygonCount(), std::size_t(8 * n));
  EXPECT_EQ(m.vertices.size(), std::size_t(8 * n));
  EXPECT_TRUE(closedAndConsistent(m));
  EXPECT_NEAR(volume(m), 0.5 * n * std::sin(2 * kPi / n) * (0.25 - 0.16) * 3.0, 1e-12);
}

TEST(Primitives, ShapeBuilders) {
  const Pose offset = makePose(Vec3(1, 2, 3), 0.1, 0.2, 0.3);
  const Shape box = makeBox(Vec3(0.1, 0.2, 0.3), offset);
  EXPECT_EQ(box.kind, Shape::Kind::Box);
  EXPECT_TRUE(box.halfExtents.isApprox(Vec3(0.1, 0.2, 0.3)));
  EXPECT_TRUE(box.offset.isApprox(offset));
  ASSERT_TRUE(box.mesh);
  EXPECT_EQ(box.mesh->polygonCount(), 12u);

  const Shape cyl = makeCylinder(0.2, 1.0);
  EXPECT_EQ(cyl.kind, Shape::Kind::Cylinder);
  EXPECT_EQ(cyl.mesh->polygonCount(), std::size_t(4 * tessellation::kCylinderSegments));
  EXPECT_DOUBLE_EQ(cyl.radius, 0.2);
  EXPECT_DOUBLE_EQ(cyl.length, 1.0);

  const Shape sph = makeSphere(0.3, offset, 10, 5);
  EXPECT_EQ(sph.kind, Shape::Kind::Sphere);
  EXPECT_EQ(sph.mesh->polygonCount(), std::size_t(2 * 10 * 4));
  EXPECT_EQ(makeSphere(0.3).mesh->polygonCount(),
            std::size_t(2 * tessellation::kSphereSegments * (tessellation::kSphereRings - 1)));

  const Shape cap = makeCapsule(0.1, 0.5);
  EXPECT_EQ(cap.kind, Shape::Kind::Capsule);
  EXPECT_EQ(cap.mesh->polygonCount(),
            std::size_t(4 * tessellation::kCapsuleSegments * tessellation::kCapsuleRings));
  EXPECT_NEAR(cap.mesh->bounds().second.z(), 0.35, 1e-12);

  auto mesh = std::make_shared<const TriangleMesh>(torusMesh(1, 0.1, 8, 4));
  const Shape ms = makeMeshShape(mesh, offset);
  EXPECT_EQ(ms.kind, Shape::Kind::Mesh);
  EXPECT_EQ(ms.mesh.get(), mesh.get());
  EXPECT_TRUE(ms.offset.isApprox(offset));
}

TEST(Primitives, BadArgumentsThrow) {
  EXPECT_THROW(boxMesh(Vec3(0, 1, 1)), Error);
  EXPECT_THROW(cylinderMesh(0.1, 1, 2), Error);
  EXPECT_THROW(cylinderMesh(-0.1, 1, 8), Error);
  EXPECT_THROW(sphereMesh(1, 8, 1), Error);
  EXPECT_THROW(capsuleMesh(0.1, -1, 8, 2), Error);
  EXPECT_THROW(torusMesh(0.1, 0.2, 8, 8), Error);
  EXPECT_THROW(tubeMesh(0.1, 0.2, 1, 8), Error);
  EXPECT_THROW(coneMesh(0.1, 0, 8), Error);
  EXPECT_THROW(makeMeshShape(nullptr), Error);
  EXPECT_THROW(makeMeshShape(std::make_shared<const TriangleMesh>()), Error);
}
