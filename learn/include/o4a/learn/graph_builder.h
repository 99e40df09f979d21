#pragma once
// Embedding a dataset with h, and building the connectivity graph (paper §III-C):
// chain edges E_o between consecutive frames plus loop closures E_p wherever f† does
// not say NOT_CONNECTED, directed, weighted by d_h = ‖x_i − x_j‖; no pruning unless
// graph.odometry_check_m asks to verify closures against the actions (closure_verification.h).
#include <cstdint>
#include <string>

#include "o4a/core/connectivity_graph.h"
#include "o4a/core/dataset.h"
#include "o4a/core/embeddings_file.h"
#include "o4a/core/progress.h"
#include "o4a/learn/options.h"

namespace o4a::learn {

class Models;

// Every frame of the dataset through h, in file order across environments.
Embeddings EmbedDataset(const Models& models, const DatasetReader& data, const ProgressCallback& progress);

// The median d_h between consecutive frames (those with a recorded action): the length of
// one action in latent units, recorded in the bundle as step_distance.
double MedianStepDistance(const Embeddings& embeddings, const DatasetReader& data);

struct GraphBuildSummary {
  std::string candidates;
  double radius = 0.0;              // latent radius used by the radius mode
  std::int64_t pairs_scored = 0;    // pairs f† was evaluated on
  bool bfloat16 = false;            // scored in bfloat16 (graph.scoring) …
  std::int64_t pairs_rescored = 0;  // … with these near ties again in float32
  std::int64_t chain_edges = 0;
  std::int64_t closure_edges = 0;          // E_p minus the chain
  bool odometry_checked = false;           // graph.odometry_check_m > 0
  std::int64_t inconsistent_closures = 0;  // f†'s closures left out: against the odometry
  std::int64_t unregistered_left_out = 0;  // … between trajectories that did not register
  std::int64_t unregistered_kept = 0;      // … the same, kept unchecked (graph.keep_unregistered)
  std::int64_t registered_trajectory_pairs = 0;
  std::int64_t cycle_inconsistent_pairs = 0;  // registrations graph.cycle_check dropped
  std::int64_t placed_trajectories = 0;       // … or placed, with train.refine_placement (its pieces)
  int components = 0;                         // weakly connected
  double seconds = 0.0;
  std::string BriefReport() const;
};

// Chain edges come from the dataset's trajectories (with their recorded actions);
// loop closures are searched within each environment only.
ConnectivityGraph BuildGraph(const Models& models, const Embeddings& embeddings, const DatasetReader& data,
                             const GraphBuildOptions& options, double margin_pos, double margin_neg,
                             const ProgressCallback& progress, GraphBuildSummary* summary);

// BuildGraph's odometry check and weights applied to the closures of `scored`, a graph BuildGraph
// made from the same embeddings and data with the check off (graph.odometry_check_m: 0): checks
// tried in seconds, without scoring the candidate pairs again. scored_name names it in errors.
ConnectivityGraph RecheckGraph(const ConnectivityGraph& scored, const std::string& scored_name,
                               const Embeddings& embeddings, const DatasetReader& data,
                               const GraphBuildOptions& options, GraphBuildSummary* summary);

}  // namespace o4a::learn
