#pragma once
// Mesh files through Assimp: OBJ, glTF/GLB, COLLADA, STL, PLY (and whatever else Assimp reads).
// The result is one triangle mesh in metres with Z up, every node transform applied.
#include <string>
#include <vector>

#include "core/mesh.hpp"

namespace porter {

/// The up axis of a file that declares none.
enum class UpAxis { Auto, X, Y, Z };

struct MeshLoadOptions {
  /// Multiplies the geometry after the file's own unit is converted to metres (OBJ, STL and PLY carry no unit:
  /// give 0.1 for a decimetre OBJ).
  double scale = 1.0;
  /// Only for OBJ, STL and PLY, which declare no up axis. Auto: OBJ is Y up (what Blender, Maya and MakeHuman
  /// export), STL and PLY are Z up (CAD and scanner convention). COLLADA follows its <up_axis>, glTF is Y up by
  /// its specification; both ignore this.
  UpAxis up = UpAxis::Auto;
};

/// What loadMesh found and decided.
struct MeshLoadReport {
  std::string format;            ///< lower-case extension: "dae", "obj", "glb", ...
  double unitToMetres = 1.0;     ///< the file's unit in metres (COLLADA <unit meter>; 1 for other formats)
  UpAxis fileUp = UpAxis::Z;     ///< the file's up axis, as declared or assumed
  std::size_t meshCount = 0;     ///< Assimp meshes merged
  std::vector<std::string> warnings;  ///< suspicious headers or sizes; the mesh is still returned
};

/// Loads every triangle of a mesh file into one mesh in metres, Z up, scaled by options.scale.
/// COLLADA <unit meter="..."> is applied (Assimp does it); when its name disagrees with its meter value (e.g.
/// name="centimeter" meter="1.0") the meter value wins, as the COLLADA specification says, and a warning is reported.
/// Throws porter::Error(path, "", what) when the file is missing, unreadable or has no triangles.
TriangleMesh loadMesh(const std::string& path, const MeshLoadOptions& options, MeshLoadReport* report = nullptr);

/// Same with default options except the scale.
TriangleMesh loadMesh(const std::string& path, double extraScale = 1.0);

}  // namespace porter
