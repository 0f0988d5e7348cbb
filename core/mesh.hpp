#pragma once
// Triangle meshes: the geometry of environments, objects and bodies. Metres, Z up.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/math.hpp"

namespace porter {

struct TriangleMesh {
  std::vector<Vec3> vertices;                 ///< metres
  std::vector<std::array<int, 3>> triangles;  ///< counter-clockwise seen from outside

  std::size_t polygonCount() const { return triangles.size(); }
  /// Appends another mesh, moved by pose.
  void append(const TriangleMesh& other, const Pose& pose = Pose::Identity());
  /// Axis-aligned bounds (min, max); zero box when empty.
  std::pair<Vec3, Vec3> bounds() const;
  /// The same mesh with every vertex moved by pose.
  TriangleMesh transformed(const Pose& pose) const;
};

using MeshPtr = std::shared_ptr<const TriangleMesh>;

/// A collision or visual shape attached to a body or object, placed by `offset` in its frame.
/// Primitives are exact for collision; `mesh` is filled for every kind (the tessellation) so that
/// drawing, export and polygon counts need no special cases.
struct Shape {
  enum class Kind { Box, Sphere, Capsule, Cylinder, Mesh };
  Kind kind = Kind::Box;
  Vec3 halfExtents = Vec3::Zero();  ///< Box
  double radius = 0;                ///< Sphere, Capsule, Cylinder
  double length = 0;                ///< Capsule (between the two sphere centres), Cylinder; along local Z
  Pose offset = Pose::Identity();   ///< placement in the owner's frame
  MeshPtr mesh;                     ///< the tessellation (Kind::Mesh: the geometry itself)
  std::string source;               ///< Kind::Mesh: the file it was loaded from, if any
  double sourceScale = 1;           ///< Kind::Mesh: scale applied to the file
};

const char* shapeKindName(Shape::Kind k);

}  // namespace porter
