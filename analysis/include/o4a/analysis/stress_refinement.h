#pragma once
// Metric MDS refinement of an embedding with Ceres: minimise Σ w_ij (‖y_i − y_j‖ − d_ij)²
// over graph edges and sampled landmark pairs, under a robust loss, so that a few
// wormhole edges (which shorten some d_ij drastically) cannot fold the map.
#include <cstdint>
#include <string>

#include "o4a/analysis/neighbor_graph.h"
#include "o4a/core/point_table.h"

namespace o4a::analysis {

struct StressOptions {
  int landmarks = 64;         // geodesic rows sampled for long-range pairs
  int pairs_per_node = 8;     // long-range pairs per node (to random landmarks)
  double robust_scale = 0.1;  // Cauchy loss knee, as a fraction of the median d_ij
  double weight_power = 1.0;  // w_ij = d_ij^-power (1: Sammon-like, local pairs weigh more)
  int max_iterations = 30;
  std::uint64_t seed = 1;
  int threads = 0;
  bool IsValid(std::string* why) const;
};

struct StressSummary {
  double initial_stress = 0.0;  // normalised: sqrt(Σ w (‖y_i−y_j‖−d)² / Σ w d²)
  double final_stress = 0.0;
  std::int64_t pairs = 0;
  int iterations = 0;
  std::string BriefReport() const;
};

// `embedding` rows are the graph's nodes; it is refined in place. The embedding's scale is
// first fitted to the distances so the refinement starts from comparable units.
StressSummary RefineStress(const NeighborGraph& graph, PointTable* embedding, const StressOptions& options);

}  // namespace o4a::analysis
