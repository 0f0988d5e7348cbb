#include "cli/gltf_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>

#include "core/error.hpp"

namespace porter::cli {
namespace {

using Json = nlohmann::json;

// GLB container (glTF 2.0 spec §4.4) and accessor constants (§3.6.2, §5.1).
constexpr std::uint32_t kMagic = 0x46546C67, kChunkJson = 0x4E4F534A, kChunkBin = 0x004E4942;
constexpr int kByte = 5120, kUnsignedByte = 5121, kShort = 5122, kUnsignedShort = 5123, kUnsignedInt = 5125,
              kFloat = 5126;

std::uint32_t u32(const std::vector<std::uint8_t>& b, std::size_t at) {
  return std::uint32_t(b[at]) | std::uint32_t(b[at + 1]) << 8 | std::uint32_t(b[at + 2]) << 16 |
         std::uint32_t(b[at + 3]) << 24;
}

/// JSON access that names the file and the JSON path of whatever is wrong.
class Reader {
public:
  Reader(const std::string& file, const Json& doc, const std::vector<std::uint8_t>& bin)
      : file_(file), doc_(doc), bin_(bin) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const { throw Error(file_, where, what); }

  const Json& array(const char* key) const {
    static const Json empty = Json::array();
    if (!doc_.contains(key)) return empty;
    const Json& a = doc_[key];
    if (!a.is_array()) fail(std::string("/") + key, "expected an array");
    return a;
  }

  const Json& object(const Json& parent, const std::string& where) const {
    if (!parent.is_object()) fail(where, "expected an object");
    return parent;
  }

  bool has(const Json& obj, const char* key) const { return obj.is_object() && obj.contains(key); }

  const Json& member(const Json& obj, const char* key, const std::string& where) const {
    if (!has(obj, key)) fail(where, std::string("missing \"") + key + "\"");
    return obj[key];
  }

  /// A non-negative integer below `limit` (an index into an array of that size).
  int index(const Json& obj, const char* key, std::size_t limit, const std::string& where) const {
    const Json& v = member(obj, key, where);
    const std::string at = where + "/" + key;
    if (!v.is_number_integer() && !v.is_number_unsigned()) fail(at, "expected an integer index");
    const long long i = v.get<long long>();
    if (i < 0 || std::size_t(i) >= limit)
      fail(at, "index " + std::to_string(i) + " out of range (" + std::to_string(limit) + " available)");
    return static_cast<int>(i);
  }

  std::size_t count(const Json& obj, const char* key, const std::string& where, std::size_t fallback,
                    bool required) const {
    if (!has(obj, key)) {
      if (required) fail(where, std::string("missing \"") + key + "\"");
      return fallback;
    }
    const Json& v = obj[key];
    if (!v.is_number_integer() && !v.is_number_unsigned()) fail(where + "/" + key, "expected an integer");
    const long long n = v.get<long long>();
    if (n < 0) fail(where + "/" + key, "must not be negative");
    return std::size_t(n);
  }

  std::string text(const Json& obj, const char* key, const std::string& where, const std::string& fallback) const {
    if (!has(obj, key)) return fallback;
    if (!obj[key].is_string()) fail(where + "/" + key, "expected a string");
    return obj[key].get<std::string>();
  }

  std::vector<double> numbers(const Json& obj, const char* key, std::size_t n, const std::string& where) const {
    const Json& v = member(obj, key, where);
    const std::string at = where + "/" + key;
    if (!v.is_array() || v.size() != n) fail(at, "expected an array of " + std::to_string(n) + " numbers");
    std::vector<double> out;
    for (const Json& x : v) {
      if (!x.is_number() || !std::isfinite(x.get<double>())) fail(at, "expected finite numbers");
      out.push_back(x.get<double>());
    }
    return out;
  }

  /// Accessor `a` read as doubles, `width` components per element. Checks the component type against `types`,
  /// the element type against `type`, and that every element lies inside its buffer view and the BIN chunk.
  std::vector<double> accessor(int a, std::initializer_list<int> types, const std::string& type, int width,
                               std::size_t* countOut = nullptr) const {
    const std::string where = "/accessors/" + std::to_string(a);
    const Json& acc = object(array("accessors")[a], where);
    if (has(acc, "sparse")) fail(where, "sparse accessors are not supported");
    const int ct = static_cast<int>(count(acc, "componentType", where, 0, true));
    if (std::find(types.begin(), types.end(), ct) == types.end())
      fail(where + "/componentType", "component type " + std::to_string(ct) + " not allowed here");
    const std::string t = text(acc, "type", where, "");
    if (t != type) fail(where + "/type", "expected \"" + type + "\", found \"" + t + "\"");
    const std::size_t n = count(acc, "count", where, 0, true);
    if (n == 0) fail(where + "/count", "must be at least 1");
    if (!has(acc, "bufferView")) fail(where, "an accessor without a bufferView is not supported");
    const int vi = index(acc, "bufferView", array("bufferViews").size(), where);
    const std::string vwhere = "/bufferViews/" + std::to_string(vi);
    const Json& view = object(array("bufferViews")[vi], vwhere);
    const int bi = index(view, "buffer", array("buffers").size(), vwhere);
    if (bi != 0 || has(array("buffers")[bi], "uri"))
      fail(vwhere + "/buffer", "only the GLB's own BIN chunk (buffer 0, no uri) is supported");
    const std::size_t viewOffset = count(view, "byteOffset", vwhere, 0, false);
    const std::size_t viewLength = count(view, "byteLength", vwhere, 0, true);
    if (viewOffset > bin_.size() || viewLength > bin_.size() - viewOffset)
      fail(vwhere, "bytes " + std::to_string(viewOffset) + "+" + std::to_string(viewLength) +
                       " run past the BIN chunk (" + std::to_string(bin_.size()) + " bytes)");
    const std::size_t size = ct == kFloat || ct == kUnsignedInt ? 4 : ct == kUnsignedShort || ct == kShort ? 2 : 1;
    const std::size_t element = size * width;
    const std::size_t stride = count(view, "byteStride", vwhere, element, false);
    if (stride < element) fail(vwhere + "/byteStride", "smaller than the element (" + std::to_string(element) + ")");
    const std::size_t offset = count(acc, "byteOffset", where, 0, false);
    if (offset % size != 0) fail(where + "/byteOffset", "not a multiple of the component size");
    if (offset > viewLength || (n - 1) > (viewLength - offset) / stride ||
        offset + (n - 1) * stride + element > viewLength)
      fail(where, std::to_string(n) + " elements do not fit in buffer view " + std::to_string(vi));
    std::vector<double> out(n * width);
    const std::uint8_t* base = bin_.data() + viewOffset + offset;
    for (std::size_t i = 0; i < n; ++i)
      for (int c = 0; c < width; ++c) {
        const std::uint8_t* p = base + i * stride + c * size;
        double v = 0;
        switch (ct) {
          case kFloat: {
            float f;
            std::memcpy(&f, p, 4);
            v = f;
            break;
          }
          case kUnsignedInt: {
            std::uint32_t u;
            std::memcpy(&u, p, 4);
            v = u;
            break;
          }
          case kUnsignedShort: {
            std::uint16_t u;
            std::memcpy(&u, p, 2);
            v = u;
            break;
          }
          case kShort: {
            std::int16_t u;
            std::memcpy(&u, p, 2);
            v = u;
            break;
          }
          case kUnsignedByte: v = *p; break;
          default: v = static_cast<std::int8_t>(*p); break;
        }
        if (!std::isfinite(v)) fail(where, "element " + std::to_string(i) + " is not finite");
        out[i * width + c] = v;
      }
    if (countOut) *countOut = n;
    return out;
  }

private:
  const std::string& file_;
  const Json& doc_;
  const std::vector<std::uint8_t>& bin_;
};

GltfMesh readMesh(const Reader& r, const Json& m, const std::string& where) {
  GltfMesh out;
  r.object(m, where);
  out.name = r.text(m, "name", where, "");
  const Json& prims = r.member(m, "primitives", where);
  if (!prims.is_array()) r.fail(where + "/primitives", "expected an array");
  for (std::size_t p = 0; p < prims.size(); ++p) {
    const std::string pw = where + "/primitives/" + std::to_string(p);
    const Json& prim = r.object(prims[p], pw);
    const std::size_t mode = r.count(prim, "mode", pw, 4, false);
    if (mode < 4) continue;  // points and lines enclose nothing
    if (mode > 6) r.fail(pw + "/mode", "unknown primitive mode " + std::to_string(mode));
    const Json& attrs = r.member(prim, "attributes", pw);
    const int pa = r.index(attrs, "POSITION", r.array("accessors").size(), pw + "/attributes");
    std::size_t nv = 0;
    const std::vector<double> pos = r.accessor(pa, {kFloat}, "VEC3", 3, &nv);
    std::vector<std::size_t> idx;
    if (r.has(prim, "indices")) {
      const int ia = r.index(prim, "indices", r.array("accessors").size(), pw);
      for (double v : r.accessor(ia, {kUnsignedByte, kUnsignedShort, kUnsignedInt}, "SCALAR", 1)) {
        if (v >= double(nv))
          r.fail("/accessors/" + std::to_string(ia),
                 "index " + std::to_string(std::size_t(v)) + " out of range (" + std::to_string(nv) + " vertices)");
        idx.push_back(std::size_t(v));
      }
    } else {
      for (std::size_t i = 0; i < nv; ++i) idx.push_back(i);
    }
    const int first = static_cast<int>(out.positions.size());
    for (std::size_t i = 0; i < nv; ++i) out.positions.emplace_back(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]);
    auto tri = [&](std::size_t a, std::size_t b, std::size_t c) {
      out.triangles.push_back({first + int(idx[a]), first + int(idx[b]), first + int(idx[c])});
    };
    if (mode == 4) {
      if (idx.size() % 3 != 0) r.fail(pw, "a triangle list needs a multiple of 3 indices, has " + std::to_string(idx.size()));
      for (std::size_t i = 0; i + 2 < idx.size(); i += 3) tri(i, i + 1, i + 2);
    } else if (mode == 5) {  // strip: every other triangle flipped to keep the winding
      for (std::size_t i = 0; i + 2 < idx.size(); ++i) i % 2 ? tri(i + 1, i, i + 2) : tri(i, i + 1, i + 2);
    } else {  // fan
      for (std::size_t i = 1; i + 1 < idx.size(); ++i) tri(0, i, i + 1);
    }
  }
  return out;
}

GltfNode readNode(const Reader& r, const Json& n, const std::string& where, std::size_t nodes, std::size_t meshes) {
  GltfNode out;
  r.object(n, where);
  out.name = r.text(n, "name", where, "");
  if (r.has(n, "mesh")) out.mesh = r.index(n, "mesh", meshes, where);
  if (r.has(n, "children")) {
    const Json& c = n["children"];
    if (!c.is_array()) r.fail(where + "/children", "expected an array");
    for (std::size_t i = 0; i < c.size(); ++i) {
      const Json wrap{{"i", c[i]}};
      out.children.push_back(r.index(wrap, "i", nodes, where + "/children/" + std::to_string(i)));
    }
  }
  if (r.has(n, "matrix")) {
    const std::vector<double> m = r.numbers(n, "matrix", 16, where);
    out.hasMatrix = true;
    for (int col = 0; col < 4; ++col)  // column-major
      for (int row = 0; row < 4; ++row) out.matrix.matrix()(row, col) = m[4 * col + row];
    if (std::abs(m[3]) + std::abs(m[7]) + std::abs(m[11]) > 0 || m[15] != 1)
      r.fail(where + "/matrix", "not an affine transform (last row must be 0 0 0 1)");
  }
  if (r.has(n, "translation")) {
    const auto t = r.numbers(n, "translation", 3, where);
    out.translation = Vec3(t[0], t[1], t[2]);
  }
  if (r.has(n, "rotation")) {
    const auto q = r.numbers(n, "rotation", 4, where);
    out.rotation = Quat(q[3], q[0], q[1], q[2]);  // glTF stores x y z w
    const double norm = out.rotation.norm();
    if (std::abs(norm - 1) > 1e-3) r.fail(where + "/rotation", "not a unit quaternion (norm " + std::to_string(norm) + ")");
    out.rotation.normalize();
  }
  if (r.has(n, "scale")) {
    const auto s = r.numbers(n, "scale", 3, where);
    out.scale = Vec3(s[0], s[1], s[2]);
  }
  if (r.has(n, "extras")) out.extras = n["extras"];
  return out;
}

GltfAnimation readAnimation(const Reader& r, const Json& a, const std::string& where, std::size_t nodes) {
  GltfAnimation out;
  r.object(a, where);
  out.name = r.text(a, "name", where, "");
  const Json& samplers = r.member(a, "samplers", where);
  const Json& channels = r.member(a, "channels", where);
  if (!samplers.is_array()) r.fail(where + "/samplers", "expected an array");
  if (!channels.is_array()) r.fail(where + "/channels", "expected an array");
  const std::size_t accessors = r.array("accessors").size();
  // Output widths are known only from the channels' paths.
  std::vector<int> width(samplers.size(), 0);
  std::vector<GltfPath> paths(samplers.size());
  for (std::size_t c = 0; c < channels.size(); ++c) {
    const std::string cw = where + "/channels/" + std::to_string(c);
    const Json& ch = r.object(channels[c], cw);
    GltfChannel g;
    g.sampler = r.index(ch, "sampler", samplers.size(), cw);
    const Json& target = r.object(r.member(ch, "target", cw), cw + "/target");
    if (!r.has(target, "node")) continue;  // allowed by the spec; an extension would say what it targets
    g.node = r.index(target, "node", nodes, cw + "/target");
    const std::string path = r.text(target, "path", cw + "/target", "");
    if (path == "translation") g.path = GltfPath::Translation;
    else if (path == "rotation") g.path = GltfPath::Rotation;
    else if (path == "scale") g.path = GltfPath::Scale;
    else if (path == "weights") g.path = GltfPath::Weights;
    else r.fail(cw + "/target/path", "unknown path \"" + path + "\"");
    const int w = g.path == GltfPath::Rotation ? 4 : g.path == GltfPath::Weights ? 1 : 3;
    if (width[g.sampler] && (width[g.sampler] != w || paths[g.sampler] != g.path))
      r.fail(cw, "sampler " + std::to_string(g.sampler) + " drives paths of different kinds");
    width[g.sampler] = w;
    paths[g.sampler] = g.path;
    out.channels.push_back(g);
  }
  for (std::size_t s = 0; s < samplers.size(); ++s) {
    const std::string sw = where + "/samplers/" + std::to_string(s);
    const Json& sm = r.object(samplers[s], sw);
    GltfSampler g;
    const std::string interp = r.text(sm, "interpolation", sw, "LINEAR");
    if (interp == "LINEAR") g.interpolation = GltfInterpolation::Linear;
    else if (interp == "STEP") g.interpolation = GltfInterpolation::Step;
    else if (interp == "CUBICSPLINE") g.interpolation = GltfInterpolation::CubicSpline;
    else r.fail(sw + "/interpolation", "unknown interpolation \"" + interp + "\"");
    const int in = r.index(sm, "input", accessors, sw);
    g.input = r.accessor(in, {kFloat}, "SCALAR", 1);
    for (std::size_t k = 1; k < g.input.size(); ++k)
      if (!(g.input[k] > g.input[k - 1]))
        r.fail("/accessors/" + std::to_string(in), "key times must increase strictly (key " + std::to_string(k) + ")");
    const int out_ = r.index(sm, "output", accessors, sw);
    g.width = width[s];
    if (g.width == 0) {  // unused sampler: read it only to check it
      out.samplers.push_back(g);
      continue;
    }
    if (paths[s] == GltfPath::Weights) {
      std::size_t n = 0;
      g.output = r.accessor(out_, {kFloat}, "SCALAR", 1, &n);
    } else {
      // Normalised integer rotations are legal glTF, but Porter writes floats and the checker wants exact keys.
      g.output = r.accessor(out_, {kFloat}, g.width == 4 ? "VEC4" : "VEC3", g.width);
    }
    const std::size_t perKey = g.interpolation == GltfInterpolation::CubicSpline ? 3 : 1;
    const std::size_t values = g.output.size() / std::size_t(g.width);
    if (paths[s] == GltfPath::Weights) {
      if (values % (g.input.size() * perKey) != 0)
        r.fail(sw, "weights output count is not a multiple of the key count");
      g.width = static_cast<int>(values / (g.input.size() * perKey));
    } else if (values != g.input.size() * perKey) {
      r.fail(sw, "output has " + std::to_string(values) + " values for " + std::to_string(g.input.size()) +
                     " keys (expected " + std::to_string(g.input.size() * perKey) + ")");
    }
    out.samplers.push_back(std::move(g));
  }
  return out;
}

}  // namespace

Eigen::Affine3d GltfNode::local() const {
  if (hasMatrix) return matrix;
  Eigen::Affine3d a = Eigen::Affine3d::Identity();
  a.translate(translation);
  a.rotate(rotation);
  a.scale(scale);
  return a;
}

int GltfDocument::findScene(const std::string& name) const {
  for (std::size_t i = 0; i < scenes.size(); ++i)
    if (scenes[i].name == name) return static_cast<int>(i);
  return -1;
}

std::vector<Eigen::Affine3d> GltfDocument::worldTransforms(const std::vector<Eigen::Affine3d>& locals) const {
  std::vector<Eigen::Affine3d> world(nodes.size(), Eigen::Affine3d::Identity());
  // Parents first: parseGlb checked that the hierarchy is a forest.
  std::vector<int> order;
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (parent[i] < 0) order.push_back(static_cast<int>(i));
  for (std::size_t k = 0; k < order.size(); ++k) {
    const int n = order[k];
    world[n] = parent[n] < 0 ? locals[n] : world[parent[n]] * locals[n];
    for (int c : nodes[n].children) order.push_back(c);
  }
  return world;
}

GltfDocument parseGlb(const std::vector<std::uint8_t>& b, const std::string& file) {
  auto fail = [&](const std::string& where, const std::string& what) -> void { throw Error(file, where, what); };
  if (b.size() < 20) fail("header", "only " + std::to_string(b.size()) + " bytes; a GLB has at least 20");
  if (u32(b, 0) != kMagic) fail("header", "not a GLB file (magic is not \"glTF\")");
  if (u32(b, 4) != 2) fail("header", "GLB version " + std::to_string(u32(b, 4)) + ", expected 2");
  if (u32(b, 8) != b.size())
    fail("header", "length field says " + std::to_string(u32(b, 8)) + " bytes, the file has " +
                       std::to_string(b.size()) + " (truncated or padded)");
  const std::size_t jsonLength = u32(b, 12);
  if (u32(b, 16) != kChunkJson) fail("byte 16", "the first chunk is not JSON");
  if (jsonLength > b.size() - 20) fail("byte 12", "the JSON chunk runs past the end of the file");
  std::vector<std::uint8_t> bin;
  std::size_t at = 20 + ((jsonLength + 3) & ~std::size_t(3));
  // Chunks after JSON: the first BIN is the buffer; unknown chunk types are skipped, as the spec asks.
  bool haveBin = false;
  while (at < b.size()) {
    if (b.size() - at < 8) fail("byte " + std::to_string(at), "a chunk header is cut short");
    const std::size_t length = u32(b, at);
    const std::uint32_t type = u32(b, at + 4);
    if (length > b.size() - at - 8) fail("byte " + std::to_string(at), "chunk runs past the end of the file");
    if (type == kChunkBin) {
      if (haveBin) fail("byte " + std::to_string(at), "a second BIN chunk");
      bin.assign(b.begin() + at + 8, b.begin() + at + 8 + length);
      haveBin = true;
    } else if (type == kChunkJson) {
      fail("byte " + std::to_string(at), "a second JSON chunk");
    }
    at += 8 + ((length + 3) & ~std::size_t(3));
  }

  GltfDocument doc;
  doc.file = file;
  try {
    doc.json = Json::parse(b.begin() + 20, b.begin() + 20 + jsonLength);
  } catch (const Json::exception& e) {
    fail("JSON chunk", std::string("does not parse: ") + e.what());
  }
  if (!doc.json.is_object()) fail("JSON chunk", "the document is not an object");
  const Reader r(file, doc.json, bin);
  if (!r.has(doc.json, "asset") || r.text(doc.json["asset"], "version", "/asset", "") != "2.0")
    fail("/asset/version", "expected \"2.0\"");
  // Required extensions change what the data mean (compressed or quantised meshes): refuse them by name.
  const Json& required = r.array("extensionsRequired");
  if (!required.empty())
    fail("/extensionsRequired", "extension " + (required[0].is_string() ? required[0].get<std::string>() : "?") +
                                    " is required and not supported");
  const Json& buffers = r.array("buffers");
  if (!buffers.empty()) {
    const std::size_t declared = r.count(r.object(buffers[0], "/buffers/0"), "byteLength", "/buffers/0", 0, true);
    if (!r.has(buffers[0], "uri") && declared > bin.size())
      fail("/buffers/0/byteLength", std::to_string(declared) + " bytes declared, the BIN chunk has " +
                                        std::to_string(bin.size()));
  }

  const Json& meshes = r.array("meshes");
  for (std::size_t i = 0; i < meshes.size(); ++i) doc.meshes.push_back(readMesh(r, meshes[i], "/meshes/" + std::to_string(i)));
  const Json& nodes = r.array("nodes");
  for (std::size_t i = 0; i < nodes.size(); ++i)
    doc.nodes.push_back(readNode(r, nodes[i], "/nodes/" + std::to_string(i), nodes.size(), doc.meshes.size()));
  doc.parent.assign(doc.nodes.size(), -1);
  for (std::size_t i = 0; i < doc.nodes.size(); ++i)
    for (int c : doc.nodes[i].children) {
      if (c == int(i)) fail("/nodes/" + std::to_string(i) + "/children", "a node cannot be its own child");
      if (doc.parent[c] >= 0)
        fail("/nodes/" + std::to_string(i) + "/children", "node " + std::to_string(c) + " has more than one parent");
      doc.parent[c] = static_cast<int>(i);
    }
  for (std::size_t i = 0; i < doc.nodes.size(); ++i) {  // with one parent each, a cycle never reaches a root
    int n = static_cast<int>(i);
    for (std::size_t steps = 0; n >= 0; ++steps) {
      if (steps > doc.nodes.size()) fail("/nodes/" + std::to_string(i), "the node hierarchy has a cycle");
      n = doc.parent[n];
    }
  }
  const Json& scenes = r.array("scenes");
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const std::string sw = "/scenes/" + std::to_string(i);
    const Json& s = r.object(scenes[i], sw);
    GltfScene g;
    g.name = r.text(s, "name", sw, "");
    if (r.has(s, "nodes")) {
      if (!s["nodes"].is_array()) fail(sw + "/nodes", "expected an array");
      for (std::size_t k = 0; k < s["nodes"].size(); ++k) {
        const Json wrap{{"i", s["nodes"][k]}};
        const int n = r.index(wrap, "i", doc.nodes.size(), sw + "/nodes/" + std::to_string(k));
        if (doc.parent[n] >= 0) fail(sw + "/nodes/" + std::to_string(k), "node " + std::to_string(n) + " is not a root");
        g.nodes.push_back(n);
      }
    }
    doc.scenes.push_back(std::move(g));
  }
  const Json& animations = r.array("animations");
  for (std::size_t i = 0; i < animations.size(); ++i)
    doc.animations.push_back(readAnimation(r, animations[i], "/animations/" + std::to_string(i), doc.nodes.size()));
  for (const GltfAnimation& a : doc.animations)
    for (const GltfChannel& c : a.channels)
      if (doc.nodes[c.node].hasMatrix && c.path != GltfPath::Weights)
        fail("/nodes/" + std::to_string(c.node), "a node given by \"matrix\" must not be animated");
  return doc;
}

GltfDocument readGlbFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path, "", "cannot open the GLB file");
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw Error(path, "", "cannot read the GLB file");
  return parseGlb(bytes, path);
}

std::vector<double> sampleAt(const GltfSampler& s, double t, bool rotation) {
  const int w = s.width;
  const bool cubic = s.interpolation == GltfInterpolation::CubicSpline;
  const std::size_t perKey = cubic ? 3 : 1;
  auto value = [&](std::size_t k) {  // the key's value (the middle element for cubic splines)
    const std::size_t at = (k * perKey + (cubic ? 1 : 0)) * w;
    return std::vector<double>(s.output.begin() + at, s.output.begin() + at + w);
  };
  auto normalised = [&](std::vector<double> v) {
    if (rotation) {
      const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3]);
      if (n > 0)
        for (double& x : v) x /= n;
    }
    return v;
  };
  const std::size_t n = s.input.size();
  if (t <= s.input.front()) return normalised(value(0));
  if (t >= s.input.back()) return normalised(value(n - 1));
  const std::size_t k = std::upper_bound(s.input.begin(), s.input.end(), t) - s.input.begin() - 1;
  const double dt = s.input[k + 1] - s.input[k];
  const double u = (t - s.input[k]) / dt;
  if (u == 0 || s.interpolation == GltfInterpolation::Step) return normalised(value(k));
  const std::vector<double> a = value(k), b = value(k + 1);
  std::vector<double> out(w);
  if (cubic) {  // Hermite, tangents scaled by the key interval (glTF spec, Appendix C)
    const double u2 = u * u, u3 = u2 * u;
    const double* outTangent = s.output.data() + (k * 3 + 2) * w;
    const double* inTangent = s.output.data() + ((k + 1) * 3) * w;
    for (int i = 0; i < w; ++i)
      out[i] = (2 * u3 - 3 * u2 + 1) * a[i] + (u3 - 2 * u2 + u) * dt * outTangent[i] + (-2 * u3 + 3 * u2) * b[i] +
               (u3 - u2) * dt * inTangent[i];
    return normalised(out);
  }
  if (rotation) {
    const Quat qa(a[3], a[0], a[1], a[2]), qb(b[3], b[0], b[1], b[2]);
    const Quat q = qa.normalized().slerp(u, qb.normalized());
    return {q.x(), q.y(), q.z(), q.w()};
  }
  for (int i = 0; i < w; ++i) out[i] = a[i] + u * (b[i] - a[i]);
  return out;
}

std::vector<Eigen::Affine3d> animatedLocals(const GltfDocument& doc, const GltfAnimation& a, double t) {
  struct Trs {
    Vec3 t, s;
    Quat r;
  };
  std::vector<Trs> trs;
  trs.reserve(doc.nodes.size());
  for (const GltfNode& n : doc.nodes) trs.push_back({n.translation, n.scale, n.rotation});
  for (const GltfChannel& c : a.channels) {
    const GltfSampler& s = a.samplers[c.sampler];
    if (c.path == GltfPath::Weights || s.width == 0) continue;
    const std::vector<double> v = sampleAt(s, t, c.path == GltfPath::Rotation);
    Trs& n = trs[c.node];
    if (c.path == GltfPath::Translation) n.t = Vec3(v[0], v[1], v[2]);
    else if (c.path == GltfPath::Scale) n.s = Vec3(v[0], v[1], v[2]);
    else n.r = Quat(v[3], v[0], v[1], v[2]);
  }
  std::vector<Eigen::Affine3d> out;
  out.reserve(doc.nodes.size());
  for (std::size_t i = 0; i < doc.nodes.size(); ++i) {
    if (doc.nodes[i].hasMatrix) {
      out.push_back(doc.nodes[i].matrix);
      continue;
    }
    Eigen::Affine3d m = Eigen::Affine3d::Identity();
    m.translate(trs[i].t);
    m.rotate(trs[i].r);
    m.scale(trs[i].s);
    out.push_back(m);
  }
  return out;
}

}  // namespace porter::cli
