#pragma once
// The roadmap of §3.1.1: configurations joined by valid local paths, kept across queries (§3.1.2).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/math.hpp"
#include "planner/local_path.hpp"
#include "planner/roadmap_fingerprint.hpp"

namespace porter::planner {

/// Guard and Connector as in Visibility PRM; Guide: seeded from a guide path; Query: a query's start or goal.
enum class NodeKind { Guard, Connector, Guide, Query };

struct RoadmapNode {
  VecX q;
  NodeKind kind = NodeKind::Guard;
};

struct RoadmapEdge {
  int a = -1, b = -1;
  double cost = 0;        ///< the local path's length
  bool directed = false;  ///< only from a to b (a forward-only walker can't walk the local path back)
  bool removed = false;   ///< failure recovery (§5.4) removes edges without renumbering
  LocalPathPtr path;      ///< from node a to node b, as steered and checked (a loaded roadmap's come later)
  /// The local path from node `from` (one of a and b) to the other end.
  LocalPathPtr pathFrom(int from) const { return from == a ? path : path->reversed(); }
};

class Roadmap {
public:
  int addNode(const VecX& q, NodeKind kind);
  /// An edge a-b along `path` (from node a's configuration to node b's), its length the cost; `directed`:
  /// usable from a to b only.
  int addEdge(int a, int b, LocalPathPtr path, bool directed = false);
  /// An edge whose local path is not built yet (a roadmap read from a file): setPath gives it one.
  int addEdge(int a, int b, double cost, bool directed = false);
  void setPath(int edge, LocalPathPtr path) { edges_.at(edge).path = std::move(path); }
  /// Removes every edge joining a and b (either direction); false when there is none.
  bool removeEdge(int a, int b);

  int numNodes() const { return static_cast<int>(nodes_.size()); }
  int numEdges() const;  ///< live edges
  int count(NodeKind kind) const;
  const RoadmapNode& node(int i) const { return nodes_.at(i); }
  const std::vector<RoadmapNode>& nodes() const { return nodes_; }
  const std::vector<RoadmapEdge>& edges() const { return edges_; }
  /// Live edges leaving node i, as indices into edges().
  const std::vector<int>& incident(int i) const { return adjacency_.at(i); }

  /// Connected component of node i, ignoring edge directions (ids are representatives; equal ids = same
  /// component). A directed roadmap may still have no path between two nodes of one component.
  int component(int i) const;
  int numComponents() const;

  /// Shortest path by A* with heuristic h(i) (must not overestimate); node indices from a to b, or nothing.
  std::optional<std::vector<int>> shortestPath(int a, int b, const std::function<double(int)>& h = nullptr) const;
  /// The local paths along a chain of nodes joined by live edges (each usable in the chain's direction), from
  /// the edges: nodes[k] to nodes[k + 1]. Throws porter::Error when two of them are not joined.
  std::vector<LocalPathPtr> localPaths(const std::vector<int>& nodes) const;

  /// Drops query nodes and their edges (after a query, to keep the learned roadmap clean).
  void removeQueryNodes();

  /// The version of the roadmap file format save() writes and load() reads (README, "Roadmap files").
  static constexpr int kFormatVersion = 2;
  /// Writes the roadmap without its query nodes, with the fingerprint of what it was learned for, atomically.
  void save(const std::string& path, const RoadmapFingerprint& fingerprint) const;
  /// Reads a roadmap file. Throws porter::Error naming the file and the reason when it is not a roadmap file,
  /// has another format version, or was learned for another scene, planner or space than `fingerprint`.
  static Roadmap load(const std::string& path, const RoadmapFingerprint& fingerprint);

private:
  int push(RoadmapEdge edge);
  void rebuildComponents() const;
  std::vector<RoadmapNode> nodes_;
  std::vector<RoadmapEdge> edges_;
  std::vector<std::vector<int>> adjacency_;
  mutable std::vector<int> parent_;  ///< union-find over nodes
  mutable bool componentsStale_ = false;
  int find(int i) const;
};

}  // namespace porter::planner
