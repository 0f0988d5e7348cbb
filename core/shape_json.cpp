#include "core/shape_json.hpp"

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/mesh_loader.hpp"
#include "core/paths.hpp"
#include "core/primitives.hpp"

namespace porter {

Shape readShape(const JsonNode& n, double scale) {
  n.requireObject();
  Pose offset = n.pose();
  offset.translation() *= scale;
  const std::string type = n["type"].string();
  if (type == "box") return makeBox(n["half_extents"].vec3() * scale, offset);
  if (type == "sphere") return makeSphere(n["radius"].positive() * scale, offset);
  if (type == "capsule") return makeCapsule(n["radius"].positive() * scale, n["length"].positive() * scale, offset);
  if (type == "cylinder") return makeCylinder(n["radius"].positive() * scale, n["length"].positive() * scale, offset);
  if (type == "mesh") {
    const std::string file = resolvePath(n["file"].string(), n.file());
    const double s = n.number("scale", 1.0) * scale;
    Shape sh;
    try {
      sh = makeMeshShape(std::make_shared<const TriangleMesh>(loadMesh(file, s)), offset);
    } catch (const Error& e) {
      throw Error(n.file(), n.path() + "/file", e.what());
    }
    sh.source = n["file"].string();
    sh.sourceScale = n.number("scale", 1.0);
    return sh;
  }
  n["type"].fail("\"box\", \"sphere\", \"capsule\", \"cylinder\" or \"mesh\"");
}

nlohmann::json writeShape(const Shape& s) {
  nlohmann::json j;
  j["type"] = shapeKindName(s.kind);
  switch (s.kind) {
    case Shape::Kind::Box: j["half_extents"] = {s.halfExtents.x(), s.halfExtents.y(), s.halfExtents.z()}; break;
    case Shape::Kind::Sphere: j["radius"] = s.radius; break;
    case Shape::Kind::Capsule:
    case Shape::Kind::Cylinder:
      j["radius"] = s.radius;
      j["length"] = s.length;
      break;
    case Shape::Kind::Mesh:
      j["file"] = s.source;
      if (s.sourceScale != 1) j["scale"] = s.sourceScale;
      break;
  }
  const Vec3 t = s.offset.translation();
  const Vec3 rpy = matrixToRpy(s.offset.linear());
  j["xyz"] = {t.x(), t.y(), t.z()};
  j["rpy"] = {rpy.x(), rpy.y(), rpy.z()};
  return j;
}

}  // namespace porter
