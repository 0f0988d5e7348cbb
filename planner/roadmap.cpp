#include "planner/roadmap.hpp"

#include <limits>
#include <nlohmann/json.hpp>
#include <queue>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/json_reader.hpp"

namespace porter::planner {

int Roadmap::addNode(const VecX& q, NodeKind kind) {
  nodes_.push_back({q, kind});
  adjacency_.emplace_back();
  parent_.push_back(numNodes() - 1);
  return numNodes() - 1;
}

int Roadmap::find(int i) const {
  if (componentsStale_) rebuildComponents();
  while (parent_[i] != i) {
    parent_[i] = parent_[parent_[i]];
    i = parent_[i];
  }
  return i;
}

int Roadmap::addEdge(int a, int b, LocalPathPtr path, bool directed) {
  if (!path) throw Error("Roadmap::addEdge: no local path for the edge " + std::to_string(a) + "-" + std::to_string(b));
  const double cost = path->length();
  return push({a, b, cost, directed, false, std::move(path)});
}

int Roadmap::addEdge(int a, int b, double cost, bool directed) { return push({a, b, cost, directed, false, nullptr}); }

int Roadmap::push(RoadmapEdge edge) {
  const int a = edge.a, b = edge.b;
  if (a < 0 || a >= numNodes() || b < 0 || b >= numNodes())
    throw Error("Roadmap::addEdge: node " + std::to_string(a < 0 || a >= numNodes() ? a : b) + " does not exist");
  edges_.push_back(std::move(edge));
  const int e = static_cast<int>(edges_.size()) - 1;
  adjacency_[a].push_back(e);
  adjacency_[b].push_back(e);
  const int ra = find(a), rb = find(b);
  if (ra != rb) parent_[ra] = rb;
  return e;
}

bool Roadmap::removeEdge(int a, int b) {
  // Every edge between the two: a node pair can be joined twice (a guide's chain and a later connection, or one
  // edge each way for forward-only walkers), and a search would take the other one straight back.
  std::vector<int> found;
  for (int e : adjacency_.at(a)) {
    const RoadmapEdge& ed = edges_[e];
    if ((ed.a == a && ed.b == b) || (ed.a == b && ed.b == a)) found.push_back(e);
  }
  for (int e : found) {
    edges_[e].removed = true;
    std::erase(adjacency_[a], e);
    std::erase(adjacency_[b], e);
  }
  if (!found.empty()) componentsStale_ = true;  // a removal can split a component
  return !found.empty();
}

void Roadmap::rebuildComponents() const {
  componentsStale_ = false;
  for (int i = 0; i < numNodes(); ++i) parent_[i] = i;
  for (const RoadmapEdge& e : edges_) {
    if (e.removed) continue;
    const int ra = find(e.a), rb = find(e.b);
    if (ra != rb) parent_[ra] = rb;
  }
}

int Roadmap::numEdges() const {
  int n = 0;
  for (const RoadmapEdge& e : edges_) n += !e.removed;
  return n;
}

int Roadmap::count(NodeKind kind) const {
  int n = 0;
  for (const RoadmapNode& nd : nodes_) n += nd.kind == kind;
  return n;
}

int Roadmap::component(int i) const { return find(i); }

int Roadmap::numComponents() const {
  int n = 0;
  for (int i = 0; i < numNodes(); ++i) n += find(i) == i;
  return n;
}

std::optional<std::vector<int>> Roadmap::shortestPath(int a, int b, const std::function<double(int)>& h) const {
  if (component(a) != component(b)) return std::nullopt;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> g(numNodes(), inf);
  std::vector<int> from(numNodes(), -1);
  std::vector<char> closed(numNodes(), 0);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  g[a] = 0;
  open.push({h ? h(a) : 0.0, a});
  while (!open.empty()) {
    const int n = open.top().second;
    open.pop();
    if (closed[n]) continue;
    closed[n] = 1;
    if (n == b) break;
    for (int e : adjacency_[n]) {
      const RoadmapEdge& ed = edges_[e];
      if (ed.directed && ed.a != n) continue;  // one way only
      const int m = ed.a == n ? ed.b : ed.a;
      const double gm = g[n] + ed.cost;
      if (gm < g[m]) {
        g[m] = gm;
        from[m] = n;
        open.push({gm + (h ? h(m) : 0.0), m});
      }
    }
  }
  if (!closed[b]) return std::nullopt;
  std::vector<int> path;
  for (int n = b; n != -1; n = from[n]) path.insert(path.begin(), n);
  return path;
}

std::vector<LocalPathPtr> Roadmap::localPaths(const std::vector<int>& nodes) const {
  std::vector<LocalPathPtr> paths;
  for (std::size_t k = 0; k + 1 < nodes.size(); ++k) {
    const int u = nodes[k], v = nodes[k + 1];
    const RoadmapEdge* found = nullptr;
    for (int e : adjacency_.at(u)) {
      const RoadmapEdge& ed = edges_[e];
      const bool forward = ed.a == u && ed.b == v, backward = !ed.directed && ed.a == v && ed.b == u;
      // One steered from u is taken as it is; any other is its reversal (steered from u too).
      if (forward || (backward && !found)) found = &ed;
      if (forward) break;
    }
    if (!found) throw Error("Roadmap::localPaths: no edge from node " + std::to_string(u) + " to " + std::to_string(v));
    if (!found->path) throw Error("Roadmap::localPaths: the edge " + std::to_string(u) + "-" + std::to_string(v) + " has no local path");
    paths.push_back(found->pathFrom(u));
  }
  return paths;
}

void Roadmap::removeQueryNodes() {
  // Query nodes are always the last ones added.
  int keep = numNodes();
  while (keep > 0 && nodes_[keep - 1].kind == NodeKind::Query) --keep;
  if (keep == numNodes()) return;
  std::vector<RoadmapEdge> edges;
  for (const RoadmapEdge& e : edges_)
    if (e.a < keep && e.b < keep) edges.push_back(e);
  nodes_.resize(keep);
  edges_.clear();
  adjacency_.assign(keep, {});
  parent_.resize(keep);
  for (int i = 0; i < keep; ++i) parent_[i] = i;
  componentsStale_ = false;
  for (RoadmapEdge& e : edges) {
    if (e.removed) continue;
    push(std::move(e));
  }
}

namespace {
constexpr const char* kFormat = "porter-roadmap";
}  // namespace

void Roadmap::save(const std::string& path, const RoadmapFingerprint& fingerprint) const {
  nlohmann::json j;
  j["format"] = kFormat;
  j["version"] = kFormatVersion;
  j["fingerprint"] = {{"scene", fingerprint.scene},
                      {"scene_fnv1a64", fingerprint.sceneHash},
                      {"planner", fingerprint.planner},
                      {"dofs", fingerprint.dofs},
                      {"filtered", fingerprint.filtered}};
  j["edge_layout"] = "[from, to, cost, directed]";
  auto& nodes = j["nodes"] = nlohmann::json::array();
  for (const RoadmapNode& n : nodes_) {
    if (n.kind == NodeKind::Query) continue;
    const char* kind = n.kind == NodeKind::Guard ? "guard" : n.kind == NodeKind::Guide ? "guide" : "connector";
    nodes.push_back({{"kind", kind},
                     {"q", std::vector<double>(n.q.data(), n.q.data() + n.q.size())}});
  }
  auto& edges = j["edges"] = nlohmann::json::array();
  for (const RoadmapEdge& e : edges_)
    if (!e.removed && nodes_[e.a].kind != NodeKind::Query && nodes_[e.b].kind != NodeKind::Query)
      edges.push_back({e.a, e.b, e.cost, e.directed ? 1 : 0});
  writeFileAtomically(path, j.dump() + "\n");
}

Roadmap Roadmap::load(const std::string& path, const RoadmapFingerprint& fingerprint) {
  const nlohmann::json doc = JsonNode::parseFile(path);
  const JsonNode root(doc, path);
  const std::string version = std::to_string(kFormatVersion);
  if (!doc.is_object() || !doc.contains("format") || !doc["format"].is_string())
    throw Error(path, "", std::string("not a Porter roadmap file (expected a JSON object with \"format\": \"") +
                              kFormat + "\")");
  const std::string format = doc["format"].get<std::string>();
  if (format == "porter-roadmap-1")
    throw Error(path, "/format", "a roadmap of format version 1, from an older build; this build reads version " +
                                     version + ": learn a new one");
  if (format != kFormat)
    throw Error(path, "/format", "not a Porter roadmap file (format \"" + format + "\", expected \"" + kFormat + "\")");
  const int v = root["version"].integer();
  if (v != kFormatVersion)
    throw Error(path, "/version", "a roadmap of format version " + std::to_string(v) + "; this build reads version " +
                                      version + ": learn a new one");
  const JsonNode fp = root["fingerprint"];
  RoadmapFingerprint made;
  made.scene = fp["scene"].string();
  made.sceneHash = fp["scene_fnv1a64"].string();
  made.planner = fp["planner"].string();
  made.dofs = fp["dofs"].integer();
  made.filtered = fp["filtered"].boolean();
  const auto differences = fingerprintDifferences(made, fingerprint);
  if (!differences.empty()) {
    std::string why = "this roadmap does not fit: ";
    for (std::size_t i = 0; i < differences.size(); ++i) why += (i ? "; " : "") + differences[i].second;
    throw Error(path, fp.path() + "/" + differences.front().first, why + "; learn a new one");
  }
  Roadmap r;
  const JsonNode nodes = root["nodes"];
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const std::string kind = nodes[i]["kind"].string();
    if (kind != "guard" && kind != "connector" && kind != "guide") nodes[i]["kind"].fail("\"guard\", \"connector\" or \"guide\"");
    const VecX q = nodes[i]["q"].vector();
    if (q.size() != made.dofs) nodes[i]["q"].fail(std::to_string(made.dofs) + " numbers (the fingerprint's dofs)");
    r.addNode(q, kind == "guard" ? NodeKind::Guard : kind == "guide" ? NodeKind::Guide : NodeKind::Connector);
  }
  const JsonNode edges = root["edges"];
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const int a = edges[i][0].integer(), b = edges[i][1].integer();
    if (a < 0 || a >= r.numNodes() || b < 0 || b >= r.numNodes())
      throw Error(path, edges[i].path(), "edge names a node that does not exist");
    r.addEdge(a, b, edges[i][2].number(), edges[i].raw().size() > 3 && edges[i][3].integer() != 0);
  }
  return r;
}

}  // namespace porter::planner
