#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "core/error.hpp"
#include "core/mesh_loader.hpp"

using namespace porter;
namespace fs = std::filesystem;

namespace {

const std::string kHouse = std::string(PORTER_SHARED_DIR) + "/data/meshes/aws_small_house/";

std::string houseMesh(const std::string& model, const std::string& file) {
  return kHouse + "aws_robomaker_residential_" + model + "/meshes/" + file;
}

Vec3 extent(const TriangleMesh& m) {
  const auto [lo, hi] = m.bounds();
  return hi - lo;
}

class TempDir {
public:
  TempDir() {
    const auto* t = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() / ("porter_mesh_loader_" + std::string(t->name()) + "_" + std::to_string(::getpid()));
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string str() const { return path_.string(); }
  std::string write(const std::string& name, const std::string& text) const {
    const std::string p = (path_ / name).string();
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }

private:
  fs::path path_;
};

// A box 1 wide (x), 2 deep and 3 tall, given in the file's own axes: `up` is the file's up axis.
const Vec3 kCorners[8] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
const int kQuads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

Vec3 boxVertex(int i, bool yUp) {
  const Vec3 c = kCorners[i].cwiseProduct(Vec3(1, 2, 3));  // x 1, y 2 (depth), z 3 (up) in Z-up terms
  return yUp ? Vec3(c.x(), c.z(), -c.y()) : c;             // Y up: up is file y, depth is file -z
}

std::string objBox(bool yUp) {
  std::string s = "# test box\n";
  for (int i = 0; i < 8; ++i) {
    const Vec3 v = boxVertex(i, yUp);
    s += "v " + std::to_string(v.x()) + " " + std::to_string(v.y()) + " " + std::to_string(v.z()) + "\n";
  }
  for (const auto& q : kQuads)
    s += "f " + std::to_string(q[0] + 1) + " " + std::to_string(q[1] + 1) + " " + std::to_string(q[2] + 1) + " " +
         std::to_string(q[3] + 1) + "\n";
  return s;
}

std::string stlBox() {
  std::string s = "solid box\n";
  for (const auto& q : kQuads) {
    for (const auto& t : {std::array<int, 3>{q[0], q[1], q[2]}, std::array<int, 3>{q[0], q[2], q[3]}}) {
      s += " facet normal 0 0 0\n  outer loop\n";
      for (int i : t) {
        const Vec3 v = boxVertex(i, false);
        s += "   vertex " + std::to_string(v.x()) + " " + std::to_string(v.y()) + " " + std::to_string(v.z()) + "\n";
      }
      s += "  endloop\n endfacet\n";
    }
  }
  return s + "endsolid box\n";
}

std::string plyBox() {
  std::string s = "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
                  "element face 6\nproperty list uchar int vertex_indices\nend_header\n";
  for (int i = 0; i < 8; ++i) {
    const Vec3 v = boxVertex(i, false);
    s += std::to_string(v.x()) + " " + std::to_string(v.y()) + " " + std::to_string(v.z()) + "\n";
  }
  for (const auto& q : kQuads)
    s += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + " " +
         std::to_string(q[3]) + "\n";
  return s;
}

/// A COLLADA quad (polylist, so it must be triangulated) with a node translation, in the given unit and axis.
std::string colladaQuad(const std::string& unitName, double meter, const std::string& upAxis) {
  return R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name=")" + unitName + R"(" meter=")" + std::to_string(meter) + R"("/><up_axis>)" + upAxis +
         R"(</up_axis></asset>
  <library_geometries>
    <geometry id="quad" name="quad">
      <mesh>
        <source id="quad-pos">
          <float_array id="quad-pos-array" count="12">0 0 0 100 0 0 100 100 0 0 100 0</float_array>
          <technique_common>
            <accessor source="#quad-pos-array" count="4" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="quad-vtx"><input semantic="POSITION" source="#quad-pos"/></vertices>
        <polylist count="1"><input semantic="VERTEX" source="#quad-vtx" offset="0"/><vcount>4</vcount><p>0 1 2 3</p></polylist>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene" name="scene">
      <node id="n" name="n">
        <matrix>1 0 0 0  0 1 0 0  0 0 1 50  0 0 0 1</matrix>
        <instance_geometry url="#quad"/>
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
}

std::string base64(const std::string& bytes) {
  static const char* a = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8 | (unsigned char)bytes[i + 2];
    out += {a[v >> 18], a[(v >> 12) & 63], a[(v >> 6) & 63], a[v & 63]};
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = (unsigned char)bytes[i] << 16;
    out += {a[v >> 18], a[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8;
    out += {a[v >> 18], a[(v >> 12) & 63], a[(v >> 6) & 63], '='};
  }
  return out;
}

/// glTF buffer: one triangle (0,0,0) (1,0,0) (0,1,0) as float positions, then uint16 indices, padded to 4 bytes.
std::string gltfBuffer() {
  const float p[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const std::uint16_t idx[4] = {0, 1, 2, 0};  // last one is padding
  std::string b(sizeof p + sizeof idx, '\0');
  std::memcpy(b.data(), p, sizeof p);
  std::memcpy(b.data() + sizeof p, idx, sizeof idx);
  return b;
}

std::string gltfJson(const std::string& bufferUri) {
  const std::string uri = bufferUri.empty() ? "" : R"(, "uri": ")" + bufferUri + "\"";
  return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
 "nodes": [{"mesh": 0, "translation": [0, 2, 0]}],
 "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
 "buffers": [{"byteLength": 44)" + uri + R"(}],
 "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
               {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}]})";
}

std::string glb() {
  std::string json = gltfJson("");
  while (json.size() % 4) json += ' ';
  const std::string bin = gltfBuffer();
  auto u32 = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
  const std::uint32_t total = 12 + 8 + json.size() + 8 + bin.size();
  return "glTF" + u32(2) + u32(total) + u32(json.size()) + "JSON" + json + u32(bin.size()) + std::string("BIN\0", 4) +
         bin;
}

bool hasVertex(const TriangleMesh& m, const Vec3& p) {
  for (const Vec3& v : m.vertices)
    if ((v - p).norm() < 1e-5) return true;
  return false;
}

}  // namespace

// The AWS house models are centimetre COLLADA, Z up, made of polygons. Real sizes, checked against their geometry.
TEST(MeshLoader, SofaInMetres) {
  MeshLoadReport rep;
  const TriangleMesh m = loadMesh(houseMesh("SofaC_01", "aws_SofaC_01_visual.DAE"), MeshLoadOptions{}, &rep);
  EXPECT_GT(m.polygonCount(), 1000u);
  EXPECT_EQ(rep.format, "dae");
  EXPECT_DOUBLE_EQ(rep.unitToMetres, 0.01);
  EXPECT_EQ(rep.fileUp, UpAxis::Z);
  EXPECT_TRUE(rep.warnings.empty());
  const Vec3 e = extent(m);
  // An L-shaped corner sofa: about 2.4 m each way, 0.97 m high, standing on z = 0.
  EXPECT_GT(std::max(e.x(), e.y()), 1.8);
  EXPECT_LT(std::max(e.x(), e.y()), 2.8);
  EXPECT_GT(e.z(), 0.8);
  EXPECT_LT(e.z(), 1.1);
  EXPECT_NEAR(m.bounds().first.z(), 0.0, 0.02);
}

TEST(MeshLoader, DeskInMetres) {
  const TriangleMesh m = loadMesh(houseMesh("ReadingDesk_01", "aws_ReadingDesk_01_visual.DAE"));
  const Vec3 e = extent(m);
  // 1.14 m wide, 0.52 m deep, 0.74 m high (raw file: x +-26.2, y +-57.2, z 0..74.3 cm).
  EXPECT_GT(std::max(e.x(), e.y()), 1.0);
  EXPECT_LT(std::max(e.x(), e.y()), 1.7);
  EXPECT_GT(std::min(e.x(), e.y()), 0.4);
  EXPECT_LT(std::min(e.x(), e.y()), 0.8);
  EXPECT_GT(e.z(), 0.70);
  EXPECT_LT(e.z(), 0.80);
  EXPECT_NEAR(e.y(), 1.1436, 0.002);  // Z up preserved: the file's y is still y
  EXPECT_NEAR(m.bounds().first.z(), 0.0, 0.01);
}

// Door_01_visual.DAE says name="centimeter" meter="1.000000"; its coordinates are in metres (z up to 2.14), so
// the meter value is right and the name is stale. The loader trusts meter and warns.
TEST(MeshLoader, DoorInconsistentUnitHeader) {
  MeshLoadReport rep;
  const TriangleMesh m = loadMesh(houseMesh("Door_01", "aws_Door_01_visual.DAE"), MeshLoadOptions{}, &rep);
  EXPECT_DOUBLE_EQ(rep.unitToMetres, 1.0);
  ASSERT_EQ(rep.warnings.size(), 1u);
  EXPECT_NE(rep.warnings[0].find("inconsistent"), std::string::npos);
  const Vec3 e = extent(m);
  EXPECT_GT(e.z(), 2.0);  // a door: 2.2 m high, 1 m wide, 15 cm thick
  EXPECT_LT(e.z(), 2.4);
  EXPECT_NEAR(e.x(), 1.0, 0.05);
  EXPECT_LT(e.y(), 0.2);
}

TEST(MeshLoader, EveryHouseModelHasAPlausibleSize) {
  int n = 0;
  for (const auto& dir : fs::directory_iterator(kHouse)) {
    if (!dir.is_directory()) continue;
    for (const auto& f : fs::directory_iterator(dir.path() / "meshes")) {
      if (f.path().string().find("_visual.DAE") == std::string::npos) continue;
      MeshLoadReport rep;
      const TriangleMesh m = loadMesh(f.path().string(), MeshLoadOptions{}, &rep);
      const Vec3 e = extent(m);
      EXPECT_GT(e.z(), 0.3) << f.path();
      EXPECT_LT(e.maxCoeff(), 3.0) << f.path();
      EXPECT_NEAR(m.bounds().first.z(), 0.0, 0.03) << f.path();  // furniture stands on the floor
      ++n;
    }
  }
  EXPECT_EQ(n, 12);
}

// An OBJ has no unit: the MakeHuman base mesh is decimetres, Y up.
TEST(MeshLoader, HumanoidObjDecimetresYUp) {
  const std::string path = std::string(PORTER_SHARED_DIR) + "/data/meshes/humanoid/makehuman_body_only.obj";
  const TriangleMesh m = loadMesh(path, 0.1);
  EXPECT_EQ(m.polygonCount(), 2u * 13378u);  // quads, triangulated
  const Vec3 e = extent(m);
  EXPECT_NEAR(e.z(), 1.666, 0.01);  // height along Z
  EXPECT_NEAR(e.x(), 0.99, 0.01);   // arm span of the A pose
  EXPECT_LT(e.y(), 0.5);            // front to back
}

TEST(MeshLoader, ObjStlPlyAxes) {
  TempDir dir;
  const Vec3 expected(1, 2, 3);
  {
    MeshLoadReport rep;
    const TriangleMesh m = loadMesh(dir.write("box_yup.obj", objBox(true)), MeshLoadOptions{}, &rep);
    EXPECT_EQ(m.polygonCount(), 12u);
    EXPECT_EQ(rep.fileUp, UpAxis::Y);
    EXPECT_TRUE(extent(m).isApprox(expected, 1e-6)) << extent(m).transpose();
  }
  {
    MeshLoadOptions o;
    o.up = UpAxis::Z;
    o.scale = 2;
    const TriangleMesh m = loadMesh(dir.write("box_zup.obj", objBox(false)), o);
    EXPECT_TRUE(extent(m).isApprox(2 * expected, 1e-6)) << extent(m).transpose();
  }
  for (const auto& [name, text] : {std::pair{"box.stl", stlBox()}, std::pair{"box.ply", plyBox()}}) {
    MeshLoadReport rep;
    const TriangleMesh m = loadMesh(dir.write(name, text), MeshLoadOptions{}, &rep);
    EXPECT_EQ(m.polygonCount(), 12u) << name;
    EXPECT_EQ(rep.fileUp, UpAxis::Z) << name;
    EXPECT_TRUE(extent(m).isApprox(expected, 1e-6)) << name << ": " << extent(m).transpose();
    // Counter-clockwise outside: positive signed volume.
    double vol = 0;
    for (const auto& t : m.triangles) vol += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6;
    EXPECT_NEAR(vol, 6.0, 1e-5) << name;
  }
}

TEST(MeshLoader, ColladaUnitAndAxis) {
  TempDir dir;
  {
    // Z up in centimetres: a 1 m quad lifted 50 cm by its node.
    MeshLoadReport rep;
    const TriangleMesh m = loadMesh(dir.write("zup.dae", colladaQuad("centimeter", 0.01, "Z_UP")), {}, &rep);
    EXPECT_EQ(m.polygonCount(), 2u);
    EXPECT_EQ(rep.fileUp, UpAxis::Z);
    EXPECT_TRUE(hasVertex(m, Vec3(1, 1, 0.5)));
    EXPECT_TRUE(hasVertex(m, Vec3(0, 0, 0.5)));
  }
  {
    // Y up: the file's +Y becomes +Z and its +Z becomes -Y.
    MeshLoadReport rep;
    const TriangleMesh m = loadMesh(dir.write("yup.dae", colladaQuad("centimeter", 0.01, "Y_UP")), {}, &rep);
    EXPECT_EQ(rep.fileUp, UpAxis::Y);
    EXPECT_TRUE(hasVertex(m, Vec3(1, -0.5, 1)));
    EXPECT_TRUE(hasVertex(m, Vec3(0, -0.5, 0)));
  }
  {
    // X up: the file's +X becomes +Z, its +Y becomes -X (right-handed).
    MeshLoadReport rep;
    const TriangleMesh m = loadMesh(dir.write("xup.dae", colladaQuad("centimeter", 0.01, "X_UP")), {}, &rep);
    EXPECT_EQ(rep.fileUp, UpAxis::X);
    EXPECT_TRUE(hasVertex(m, Vec3(0, -0.5, 1)));
    EXPECT_TRUE(hasVertex(m, Vec3(-1, -0.5, 1)));
  }
  {
    MeshLoadReport rep;
    const TriangleMesh m = loadMesh(dir.write("inch.dae", colladaQuad("inch", 0.0254, "Z_UP")), {}, &rep);
    EXPECT_TRUE(rep.warnings.empty());
    EXPECT_TRUE(hasVertex(m, Vec3(2.54, 2.54, 1.27)));
  }
}

TEST(MeshLoader, GltfAndGlbAreYUp) {
  TempDir dir;
  const std::string gltf = gltfJson("data:application/octet-stream;base64," + base64(gltfBuffer()));
  for (const std::string& path : {dir.write("tri.gltf", gltf), dir.write("tri.glb", glb())}) {
    MeshLoadReport rep;
    const TriangleMesh m = loadMesh(path, MeshLoadOptions{}, &rep);
    ASSERT_EQ(m.polygonCount(), 1u) << path;
    EXPECT_EQ(rep.fileUp, UpAxis::Y);
    // glTF (x, y, z) -> (x, -z, y), after the node's translation of 2 along glTF +Y (up).
    EXPECT_TRUE(hasVertex(m, Vec3(0, 0, 2))) << path;
    EXPECT_TRUE(hasVertex(m, Vec3(1, 0, 2))) << path;
    EXPECT_TRUE(hasVertex(m, Vec3(0, 0, 3))) << path;
  }
}

TEST(MeshLoader, ErrorsNameTheFile) {
  TempDir dir;
  const std::string missing = "/nonexistent/porter/nothing.obj";
  try {
    loadMesh(missing);
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), missing);
  }
  EXPECT_THROW(loadMesh(dir.write("empty.obj", "")), Error);
  EXPECT_THROW(loadMesh(dir.write("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n")), Error);
  EXPECT_THROW(loadMesh(dir.write("lines.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n")), Error);
  EXPECT_THROW(loadMesh(dir.write("garbage.stl", "this is not an stl file at all")), Error);
  EXPECT_THROW(loadMesh(dir.write("garbage.dae", "<COLLADA><broken")), Error);
  EXPECT_THROW(loadMesh(dir.write("box.obj", objBox(true)), 0.0), Error);
  EXPECT_THROW(loadMesh(dir.str()), Error);
}
