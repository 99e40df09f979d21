#pragma once
// The directed connectivity graph over dataset frames (paper §III-C): chain edges E_o
// between consecutive frames plus loop-closure edges E_p from the inverse kinematics
// head, weighted by the local metric d_h. Stored as CSR; Dijkstra from any source.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace o4a {

struct GraphEdge {
  std::int32_t source = 0;
  std::int32_t target = 0;
  float weight = 0.0f;
  std::int8_t action = -1;  // the action the edge stands for (Action id), -1 unknown
  bool chain = false;       // observed consecutive frames (E_o)
};

class ConnectivityGraph {
 public:
  ConnectivityGraph() = default;
  // Duplicate (source, target) pairs are merged: a chain edge wins, else the first.
  ConnectivityGraph(std::int32_t num_nodes, std::vector<GraphEdge> edges);

  std::int32_t num_nodes() const { return num_nodes_; }
  std::int64_t num_edges() const { return static_cast<std::int64_t>(targets_.size()); }
  std::int64_t num_chain_edges() const;
  // Out-edges of node u are [offsets()[u], offsets()[u + 1]).
  const std::vector<std::int64_t>& offsets() const { return offsets_; }
  const std::vector<std::int32_t>& targets() const { return targets_; }
  const std::vector<float>& weights() const { return weights_; }
  const std::vector<std::int8_t>& actions() const { return actions_; }
  const std::vector<std::uint8_t>& chain() const { return chain_; }
  std::vector<GraphEdge> Edges() const;

  // Every edge turned around (paths *to* a node are paths from it in the reverse), with
  // unit weights when `unit_weights` (hop counts).
  ConnectivityGraph Reversed(bool unit_weights = false) const;
  // The closures that stand for a motion (neither chain edges nor STOP closures) weighed `factor`
  // times: f† names a closure's motion rightly far less often than "the same view" (docs/LEARNING.md).
  ConnectivityGraph WithMotionClosuresWeighed(double factor) const;
  // Shortest-path lengths from `source` along directed edges (+inf when unreachable).
  std::vector<float> Dijkstra(std::int32_t source) const;
  // u's next edge on a shortest path, given every node's distance `to` the path's end (Dijkstra
  // on the reversed graph): the out-edge minimising its weight (1 with unit_weights) + to[target]
  // among targets strictly nearer than u, so that following such edges always ends; -1 if none.
  std::int64_t NextEdgeTowards(const std::vector<float>& to, std::int32_t u, bool unit_weights = false) const;
  // Weakly connected components: label per node, and their count.
  std::vector<std::int32_t> WeakComponents(std::int32_t* count) const;

 private:
  std::int32_t num_nodes_ = 0;
  std::vector<std::int64_t> offsets_{0};
  std::vector<std::int32_t> targets_;
  std::vector<float> weights_;
  std::vector<std::int8_t> actions_;
  std::vector<std::uint8_t> chain_;
};

constexpr float kGraphUnreachable = std::numeric_limits<float>::infinity();

// graph.h5 (docs/FORMATS.md). Readers validate node ids, weights and the format version.
void WriteGraphH5(const ConnectivityGraph& graph, const std::string& path, const std::string& config_yaml);
ConnectivityGraph ReadGraphH5(const std::string& path);
// Directed GraphML: nodes carry `frame`, edges `weight`, `action` and `chain`.
void WriteGraphML(const ConnectivityGraph& graph, const std::string& path);
// Reads GraphML written by o4a or by other tools (networkx): node i is the node whose `frame`
// is i (document order when no node has `frame`); edge keys are found by attr.name. An
// undirected graph gives both directions. `has_chain` tells whether edges carried `chain`.
// InputError for malformed XML, unknown node ids, duplicate or missing frames, NaN weights.
ConnectivityGraph ReadGraphML(const std::string& path, bool* has_chain = nullptr);
// graph.h5 or, for a path ending in .graphml, GraphML (`has_chain` as ReadGraphML; always
// true for graph.h5).
ConnectivityGraph ReadGraphFile(const std::string& path, bool* has_chain = nullptr);

}  // namespace o4a
