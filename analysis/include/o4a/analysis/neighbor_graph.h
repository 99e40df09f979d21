#pragma once
// An undirected weighted graph over points (CSR), built from k nearest neighbours or from
// a connectivity graph, with many-source shortest paths: the geodesic step of Isomap.
#include <cstdint>
#include <vector>

#include "o4a/core/connectivity_graph.h"
#include "o4a/core/point_table.h"
#include "o4a/core/progress.h"

namespace o4a::analysis {

struct NeighborGraph {
  std::int32_t num_nodes = 0;
  std::vector<std::int64_t> offsets{0};  // out-edges of u: [offsets[u], offsets[u + 1])
  std::vector<std::int32_t> targets;
  std::vector<float> weights;

  // Component label per node, and the number of components.
  std::vector<std::int32_t> Components(std::int32_t* count) const;
  // The subgraph on `nodes` (renumbered 0..nodes.size()-1 in that order).
  NeighborGraph Induced(const std::vector<std::int32_t>& nodes) const;
};

// Each point joined to its k nearest neighbours (Euclidean, k-d tree), symmetrised: the
// graph scikit-learn's Isomap builds.
NeighborGraph BuildKnnGraph(const PointTable& points, int k);
// The undirected version of a directed graph: an edge wherever either direction exists,
// weighted by the shorter one. Self-loops are dropped.
NeighborGraph Undirected(const ConnectivityGraph& graph);

// Row s holds the shortest-path lengths from sources[s] to every node (+inf when
// unreachable), sources.size() × num_nodes floats. Parallel over sources.
std::vector<float> ShortestPathRows(const NeighborGraph& graph, const std::vector<std::int32_t>& sources,
                                    int threads, const ProgressCallback& progress = nullptr);

}  // namespace o4a::analysis
