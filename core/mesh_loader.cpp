#include "core/mesh_loader.hpp"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace porter {

namespace {

// Facts about Assimp 5.2 that this file relies on (checked on the AWS small-house COLLADA files):
// - COLLADA: it scales by <unit meter> and rotates <up_axis> to Y up, in the root node's transform, which
//   PreTransformVertices bakes into the vertices. It has no option to skip the unit in this version.
// - glTF is Y up and in metres by specification; Assimp leaves it as it is.
// - OBJ, STL and PLY come out exactly as written.
// So everything leaving Assimp is "Y up" except where we know the file's own axis (OBJ/STL/PLY).

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

/// Value of attribute `name` inside the tag text, or "".
std::string attribute(const std::string& tag, const std::string& name) {
  const std::size_t at = tag.find(name + "=");
  if (at == std::string::npos || at + name.size() + 1 >= tag.size()) return "";
  const char quote = tag[at + name.size() + 1];
  const std::size_t start = at + name.size() + 2, end = tag.find(quote, start);
  return end == std::string::npos ? "" : tag.substr(start, end - start);
}

/// Metres per unit for a COLLADA unit name, or 0 when the name is unknown.
double metresForUnitName(const std::string& n) {
  static const std::pair<const char*, double> table[] = {
      {"meter", 1},        {"metre", 1},          {"m", 1},        {"centimeter", 0.01}, {"centimetre", 0.01},
      {"cm", 0.01},        {"millimeter", 0.001}, {"millimetre", 0.001}, {"mm", 0.001}, {"decimeter", 0.1},
      {"decimetre", 0.1},  {"kilometer", 1000},   {"kilometre", 1000},   {"inch", 0.0254}, {"inches", 0.0254},
      {"foot", 0.3048},    {"feet", 0.3048}};
  for (const auto& [name, m] : table)
    if (n == name) return m;
  return 0;
}

/// Reads <unit> and <up_axis> from a COLLADA file's <asset> header (it comes first in the file).
void readColladaHeader(const std::string& path, MeshLoadReport& rep) {
  std::ifstream in(path, std::ios::binary);
  std::string head(64 * 1024, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  const std::size_t assetEnd = head.find("</asset>");
  if (assetEnd != std::string::npos) head.resize(assetEnd);

  rep.unitToMetres = 1.0;  // COLLADA default
  const std::size_t u = head.find("<unit");
  if (u != std::string::npos) {
    const std::string tag = head.substr(u, head.find('>', u) - u);
    const std::string meter = attribute(tag, "meter"), name = lower(attribute(tag, "name"));
    if (!meter.empty()) rep.unitToMetres = std::strtod(meter.c_str(), nullptr);
    const double expected = metresForUnitName(name);
    if (expected > 0 && rep.unitToMetres > 0 && std::abs(expected / rep.unitToMetres - 1) > 1e-3) {
      std::ostringstream w;
      w << "COLLADA <unit> is inconsistent: name=\"" << name << "\" but meter=\"" << meter
        << "\"; the meter value is used (it is the normative one)";
      rep.warnings.push_back(w.str());
    }
  }
  rep.fileUp = UpAxis::Y;  // COLLADA default
  const std::size_t a = head.find("<up_axis>");
  if (a != std::string::npos) {
    const std::string v = head.substr(a + 9, 6);
    if (v.rfind("X_UP", 0) == 0) rep.fileUp = UpAxis::X;
    if (v.rfind("Z_UP", 0) == 0) rep.fileUp = UpAxis::Z;
  }
}

/// Rotation taking the `up` axis to +Z, right-handed (Y up: (x, y, z) -> (x, -z, y)).
Mat3 toZUp(UpAxis up) {
  Mat3 R = Mat3::Identity();
  if (up == UpAxis::Y) R << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  if (up == UpAxis::X) R << 0, 0, -1, 0, 1, 0, 1, 0, 0;
  return R;
}

// Sizes outside these bounds mean a wrong unit far more often than a real object.
constexpr double kSmallestPlausible = 1e-3;  // metres, bounding-box diagonal
constexpr double kLargestPlausible = 1e3;

}  // namespace

TriangleMesh loadMesh(const std::string& path, const MeshLoadOptions& options, MeshLoadReport* report) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(path, "", "mesh file not found");
  if (!(options.scale > 0) || !std::isfinite(options.scale)) throw Error(path, "", "scale must be > 0");

  MeshLoadReport rep;
  rep.format = lower(std::filesystem::path(path).extension().string());
  if (!rep.format.empty() && rep.format.front() == '.') rep.format.erase(0, 1);

  Assimp::Importer importer;
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                                     aiProcess_PreTransformVertices | aiProcess_SortByPType);
  if (!scene || !scene->mRootNode) throw Error(path, "", std::string("cannot read: ") + importer.GetErrorString());

  // The axis of what Assimp hands back (see the facts at the top).
  UpAxis delivered = UpAxis::Y;
  if (rep.format == "dae") {
    readColladaHeader(path, rep);
  } else if (rep.format == "gltf" || rep.format == "glb") {
    rep.fileUp = UpAxis::Y;
  } else if (rep.format == "obj" || rep.format == "stl" || rep.format == "ply") {
    const UpAxis fallback = rep.format == "obj" ? UpAxis::Y : UpAxis::Z;
    rep.fileUp = delivered = options.up == UpAxis::Auto ? fallback : options.up;
  } else {
    rep.fileUp = UpAxis::Y;  // Assimp's own convention for the rest
  }

  const Mat3 R = options.scale * toZUp(delivered);
  TriangleMesh mesh;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
    const aiMesh* m = scene->mMeshes[i];
    if (!(m->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    ++rep.meshCount;
    const int base = static_cast<int>(mesh.vertices.size());
    mesh.vertices.reserve(mesh.vertices.size() + m->mNumVertices);
    for (unsigned v = 0; v < m->mNumVertices; ++v) {
      const aiVector3D& p = m->mVertices[v];
      mesh.vertices.push_back(R * Vec3(p.x, p.y, p.z));
    }
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      const aiFace& face = m->mFaces[f];
      if (face.mNumIndices != 3) continue;
      mesh.triangles.push_back({base + int(face.mIndices[0]), base + int(face.mIndices[1]), base + int(face.mIndices[2])});
    }
  }
  if (mesh.triangles.empty()) throw Error(path, "", "the file has no triangles");

  const auto [lo, hi] = mesh.bounds();
  const double diagonal = (hi - lo).norm();
  if (diagonal < kSmallestPlausible || diagonal > kLargestPlausible) {
    std::ostringstream w;
    w << "implausible size: the bounding box diagonal is " << diagonal << " m (wrong unit or scale?)";
    rep.warnings.push_back(w.str());
  }
  if (report) *report = std::move(rep);
  return mesh;
}

TriangleMesh loadMesh(const std::string& path, double extraScale) {
  MeshLoadOptions o;
  o.scale = extraScale;
  return loadMesh(path, o);
}

}  // namespace porter
