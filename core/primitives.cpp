#include "core/primitives.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"

namespace porter {

namespace {

void require(bool ok, const char* fn, const char* what) {
  if (!ok) throw Error(std::string(fn) + ": " + what);
}

int addVertex(TriangleMesh& m, const Vec3& v) {
  m.vertices.push_back(v);
  return static_cast<int>(m.vertices.size()) - 1;
}

/// Quad a-b-c-d, counter-clockwise seen from outside.
void addQuad(TriangleMesh& m, int a, int b, int c, int d) {
  m.triangles.push_back({a, b, c});
  m.triangles.push_back({a, c, d});
}

/// Ring of n vertices at height z, starting on +X, counter-clockwise seen from +Z. Returns the first index.
int addRing(TriangleMesh& m, double radius, double z, int n) {
  const int first = static_cast<int>(m.vertices.size());
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * i / n;
    m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), z);
  }
  return first;
}

/// Side band between a lower and an upper ring of n vertices each.
void addBand(TriangleMesh& m, int lower, int upper, int n) {
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    addQuad(m, lower + i, lower + j, upper + j, upper + i);
  }
}

/// Fan from `centre` to a ring; `up` says whether the fan faces +Z.
void addFan(TriangleMesh& m, int centre, int ring, int n, bool up) {
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    if (up)
      m.triangles.push_back({centre, ring + i, ring + j});
    else
      m.triangles.push_back({centre, ring + j, ring + i});
  }
}

/// Closed surface of revolution about Z: poles at zTop and zBottom, rings (radius, z) listed from top to bottom.
/// 2n fan triangles plus 2n per band between consecutive rings.
TriangleMesh lathe(const std::vector<std::pair<double, double>>& rings, double zTop, double zBottom, int n) {
  TriangleMesh m;
  m.vertices.reserve(rings.size() * n + 2);
  m.triangles.reserve(2 * n * rings.size());
  const int top = addVertex(m, Vec3(0, 0, zTop));
  std::vector<int> first;
  for (const auto& [r, z] : rings) first.push_back(addRing(m, r, z, n));
  const int bottom = addVertex(m, Vec3(0, 0, zBottom));
  addFan(m, top, first.front(), n, true);
  for (std::size_t k = 0; k + 1 < first.size(); ++k) addBand(m, first[k + 1], first[k], n);
  addFan(m, bottom, first.back(), n, false);
  return m;
}

}  // namespace

TriangleMesh boxMesh(const Vec3& h) {
  require(h.minCoeff() > 0, "boxMesh", "half extents must be > 0");
  TriangleMesh m;
  m.vertices.reserve(24);
  m.triangles.reserve(12);
  for (int k = 0; k < 3; ++k) {
    for (double s : {1.0, -1.0}) {
      // u x v is the outward normal s * e_k.
      Vec3 u = Vec3::Unit((k + 1) % 3), v = Vec3::Unit((k + 2) % 3);
      if (s < 0) std::swap(u, v);
      const Vec3 c = s * h[k] * Vec3::Unit(k);
      const Vec3 hu = u * h.dot(u.cwiseAbs()), hv = v * h.dot(v.cwiseAbs());
      const int a = addVertex(m, c - hu - hv);
      addVertex(m, c + hu - hv);
      addVertex(m, c + hu + hv);
      addVertex(m, c - hu + hv);
      addQuad(m, a, a + 1, a + 2, a + 3);
    }
  }
  return m;
}

TriangleMesh cylinderMesh(double radius, double length, int n) {
  require(radius > 0 && length > 0, "cylinderMesh", "radius and length must be > 0");
  require(n >= 3, "cylinderMesh", "segments must be >= 3");
  TriangleMesh m;
  m.vertices.reserve(4 * n + 2);
  m.triangles.reserve(4 * n);
  const double hz = length / 2;
  addBand(m, addRing(m, radius, -hz, n), addRing(m, radius, hz, n), n);
  const int topC = addVertex(m, Vec3(0, 0, hz));
  addFan(m, topC, addRing(m, radius, hz, n), n, true);
  const int botC = addVertex(m, Vec3(0, 0, -hz));
  addFan(m, botC, addRing(m, radius, -hz, n), n, false);
  return m;
}

TriangleMesh sphereMesh(double radius, int segments, int rings) {
  require(radius > 0, "sphereMesh", "radius must be > 0");
  require(segments >= 3 && rings >= 2, "sphereMesh", "segments must be >= 3 and rings >= 2");
  std::vector<std::pair<double, double>> profile;
  for (int k = 1; k < rings; ++k) {
    const double polar = kPi * k / rings;
    profile.emplace_back(radius * std::sin(polar), radius * std::cos(polar));
  }
  return lathe(profile, radius, -radius, segments);
}

TriangleMesh capsuleMesh(double radius, double length, int segments, int rings) {
  require(radius > 0 && length >= 0, "capsuleMesh", "radius must be > 0 and length >= 0");
  require(segments >= 3 && rings >= 1, "capsuleMesh", "segments must be >= 3 and rings >= 1");
  const double hz = length / 2;
  std::vector<std::pair<double, double>> profile;
  for (int k = 1; k <= rings; ++k) {  // top hemisphere, down to its equator
    const double polar = 0.5 * kPi * k / rings;
    profile.emplace_back(radius * std::sin(polar), hz + radius * std::cos(polar));
  }
  for (int k = 0; k < rings; ++k) {  // bottom hemisphere, from its equator
    const double polar = 0.5 * kPi * (1.0 + double(k) / rings);
    profile.emplace_back(radius * std::sin(polar), -hz + radius * std::cos(polar));
  }
  return lathe(profile, hz + radius, -hz - radius, segments);
}

TriangleMesh coneMesh(double radius, double height, int n) {
  require(radius > 0 && height > 0, "coneMesh", "radius and height must be > 0");
  require(n >= 3, "coneMesh", "segments must be >= 3");
  TriangleMesh m;
  const double hz = height / 2;
  const int side = addRing(m, radius, -hz, n);
  const int apex = addVertex(m, Vec3(0, 0, hz));
  for (int i = 0; i < n; ++i) m.triangles.push_back({side + i, side + (i + 1) % n, apex});
  const int c = addVertex(m, Vec3(0, 0, -hz));
  addFan(m, c, addRing(m, radius, -hz, n), n, false);
  return m;
}

TriangleMesh torusMesh(double majorRadius, double minorRadius, int majorSegments, int minorSegments, double sweep) {
  require(majorRadius > minorRadius && minorRadius > 0, "torusMesh", "need majorRadius > minorRadius > 0");
  require(sweep > 0 && sweep <= 2 * kPi + 1e-12, "torusMesh", "sweep must be in (0, 2 pi]");
  const bool closed = sweep >= 2 * kPi - 1e-12;
  require(minorSegments >= 3 && majorSegments >= (closed ? 3 : 1), "torusMesh", "too few segments");
  const int nu = majorSegments, nv = minorSegments;
  const int rings = closed ? nu : nu + 1;
  TriangleMesh m;
  m.vertices.reserve(rings * nv);
  for (int i = 0; i < rings; ++i) {
    const double u = sweep * i / nu;
    const Vec3 d(std::cos(u), std::sin(u), 0);
    for (int j = 0; j < nv; ++j) {
      const double v = 2 * kPi * j / nv;
      m.vertices.push_back(majorRadius * d + minorRadius * (std::cos(v) * d + std::sin(v) * Vec3::UnitZ()));
    }
  }
  m.triangles.reserve(2 * nu * nv);
  for (int i = 0; i < nu; ++i) {
    const int i1 = (i + 1) % rings;
    for (int j = 0; j < nv; ++j) {
      const int j1 = (j + 1) % nv;
      addQuad(m, i * nv + j, i1 * nv + j, i1 * nv + j1, i * nv + j1);
    }
  }
  return m;
}

TriangleMesh tubeMesh(double outerRadius, double innerRadius, double length, int n) {
  require(outerRadius > innerRadius && innerRadius > 0 && length > 0, "tubeMesh",
          "need outerRadius > innerRadius > 0 and length > 0");
  require(n >= 3, "tubeMesh", "segments must be >= 3");
  TriangleMesh m;
  m.vertices.reserve(8 * n);
  m.triangles.reserve(8 * n);
  const double hz = length / 2;
  addBand(m, addRing(m, outerRadius, -hz, n), addRing(m, outerRadius, hz, n), n);
  {
    // Inner wall faces the axis: the band with its winding reversed.
    const int lo = addRing(m, innerRadius, -hz, n), hi = addRing(m, innerRadius, hz, n);
    for (int i = 0; i < n; ++i) {
      const int j = (i + 1) % n;
      addQuad(m, lo + i, hi + i, hi + j, lo + j);
    }
  }
  for (double s : {1.0, -1.0}) {  // annular ends, +Z then -Z
    const int in = addRing(m, innerRadius, s * hz, n), out = addRing(m, outerRadius, s * hz, n);
    for (int i = 0; i < n; ++i) {
      const int j = (i + 1) % n;
      if (s > 0)
        addQuad(m, in + i, out + i, out + j, in + j);
      else
        addQuad(m, in + i, in + j, out + j, out + i);
    }
  }
  return m;
}

Shape makeBox(const Vec3& halfExtents, const Pose& offset) {
  Shape s;
  s.kind = Shape::Kind::Box;
  s.halfExtents = halfExtents;
  s.offset = offset;
  s.mesh = std::make_shared<const TriangleMesh>(boxMesh(halfExtents));
  return s;
}

Shape makeSphere(double radius, const Pose& offset, int segments, int rings) {
  Shape s;
  s.kind = Shape::Kind::Sphere;
  s.radius = radius;
  s.offset = offset;
  s.mesh = std::make_shared<const TriangleMesh>(sphereMesh(radius, segments, rings));
  return s;
}

Shape makeCapsule(double radius, double length, const Pose& offset, int segments, int rings) {
  Shape s;
  s.kind = Shape::Kind::Capsule;
  s.radius = radius;
  s.length = length;
  s.offset = offset;
  s.mesh = std::make_shared<const TriangleMesh>(capsuleMesh(radius, length, segments, rings));
  return s;
}

Shape makeCylinder(double radius, double length, const Pose& offset, int segments) {
  Shape s;
  s.kind = Shape::Kind::Cylinder;
  s.radius = radius;
  s.length = length;
  s.offset = offset;
  s.mesh = std::make_shared<const TriangleMesh>(cylinderMesh(radius, length, segments));
  return s;
}

Shape makeMeshShape(MeshPtr mesh, const Pose& offset) {
  require(mesh && !mesh->triangles.empty(), "makeMeshShape", "the mesh has no triangles");
  Shape s;
  s.kind = Shape::Kind::Mesh;
  s.offset = offset;
  s.mesh = std::move(mesh);
  return s;
}

}  // namespace porter
