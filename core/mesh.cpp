#include "core/mesh.hpp"

namespace porter {

void TriangleMesh::append(const TriangleMesh& other, const Pose& pose) {
  const int base = static_cast<int>(vertices.size());
  vertices.reserve(vertices.size() + other.vertices.size());
  for (const Vec3& v : other.vertices) vertices.push_back(pose * v);
  triangles.reserve(triangles.size() + other.triangles.size());
  for (const auto& t : other.triangles) triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

std::pair<Vec3, Vec3> TriangleMesh::bounds() const {
  if (vertices.empty()) return {Vec3::Zero(), Vec3::Zero()};
  Vec3 lo = vertices.front(), hi = vertices.front();
  for (const Vec3& v : vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return {lo, hi};
}

TriangleMesh TriangleMesh::transformed(const Pose& pose) const {
  TriangleMesh m;
  m.append(*this, pose);
  return m;
}

const char* shapeKindName(Shape::Kind k) {
  switch (k) {
    case Shape::Kind::Box: return "box";
    case Shape::Kind::Sphere: return "sphere";
    case Shape::Kind::Capsule: return "capsule";
    case Shape::Kind::Cylinder: return "cylinder";
    case Shape::Kind::Mesh: return "mesh";
  }
  return "?";
}

}  // namespace porter
