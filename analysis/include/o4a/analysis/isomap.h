#pragma once
// Isomap (Tenenbaum et al. 2000) on points or directly on a connectivity graph: geodesics
// by Dijkstra, classical MDS by an iterative eigen-solver (Spectra) that never forms the
// dense N×N kernel. Landmark Isomap (de Silva & Tenenbaum 2004) for large N uses memory
// O(N · landmarks). Disconnected input is embedded on its largest component.
#include <cstdint>
#include <string>
#include <vector>

#include "o4a/analysis/neighbor_graph.h"
#include "o4a/core/point_table.h"
#include "o4a/core/progress.h"

namespace o4a::analysis {

struct IsomapOptions {
  int k = 10;          // neighbours of the kNN graph (points input only)
  int dims = 2;        // output dimensions
  int landmarks = -1;  // -1: automatic (all points up to full_isomap_max, else auto_landmarks); 0: all
  int full_isomap_max = 4000;
  int auto_landmarks = 1000;
  std::uint64_t seed = 1;  // landmark choice
  int threads = 0;         // 0: all cores
  bool IsValid(std::string* why) const;
};

struct IsomapResult {
  PointTable embedding;             // one row per embedded node
  std::vector<std::int32_t> nodes;  // input index of each embedded row (largest component)
  std::vector<double> eigenvalues;  // of the MDS kernel, largest first
  std::int32_t components = 0;      // of the neighbourhood graph
  std::int64_t dropped = 0;         // nodes outside the largest component
  int landmarks_used = 0;           // == nodes.size() for full Isomap
  double seconds = 0.0;
  std::string BriefReport() const;
};

IsomapResult IsomapFromPoints(const PointTable& points, const IsomapOptions& options,
                              const ProgressCallback& progress = nullptr);
// Geodesics along the (undirected version of the) graph's weighted edges.
IsomapResult IsomapFromGraph(const NeighborGraph& graph, const IsomapOptions& options,
                             const ProgressCallback& progress = nullptr);

}  // namespace o4a::analysis
