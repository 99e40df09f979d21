#pragma once
// Training of the heads on cached embeddings (never re-running the CNN): f† refined on
// labelled near pairs, the forward kinematics head f and the geodesic regressors p+ on
// the connectivity graph (paper §III-C).
#include <string>
#include <vector>

#include "o4a/core/connectivity_graph.h"
#include "o4a/core/dataset.h"
#include "o4a/core/embeddings_file.h"
#include "o4a/core/progress.h"
#include "o4a/learn/options.h"
#include "o4a/learn/training_run.h"

namespace o4a::learn {

struct HeadTrainSummary : TrainingRun {
  std::string module;        // "fk" or "geodesic/<env>"
  std::int64_t samples = 0;  // fk: labelled edges; geodesic: nodes of the environment
  int components = 0;        // geodesic: weak components of the environment's graph
  std::string BriefReport() const;
};

struct IkRefineSummary : TrainingRun {
  // Held-out trajectories, before -> after: f†'s action on consecutive frames, and the
  // share of near pairs (2..near_max_offset steps, not one action apart) it calls NOT_CONNECTED.
  double action_accuracy_before = 0.0, action_accuracy_after = 0.0;
  double near_rejection_before = 0.0, near_rejection_after = 0.0;
  // Held-out revisits (see IkRefineOptions) that are not one action apart, rejected.
  double revisit_rejection_before = 0.0, revisit_rejection_after = 0.0;
  std::int64_t revisit_pairs = 0;  // training revisit pairs found
  // Registered pairs (see IkRefineOptions): trajectory pairs registered (and dropped by the cycle
  // check), training pairs found, and the share of held-out ones (a held-out trajectory's) f† rejects.
  std::int64_t registered_trajectory_pairs = 0, registered_pairs = 0, cycle_inconsistent_pairs = 0;
  double registered_rejection_before = 0.0, registered_rejection_after = 0.0;
  std::int64_t val_pairs = 0;
  // Dead reckoning against f†'s closures within trajectories, by span (dead_reckoning_agreement.h),
  // before refining: how far the actions can be trusted; 0 when over every span.
  std::string dead_reckoning;
  int dead_reckoning_holding_span = 0;
  std::string BriefReport() const;
};

// Refines the bundle's f† (ik.pt, in place) on pairs of cached embeddings labelled from the
// dataset's actions alone: consecutive frames, near pairs and reversed pairs by dead
// reckoning, STOP, random pairs as NOT_CONNECTED. `data` supplies actions and trajectories.
IkRefineSummary RefineInverseKinematics(const std::string& bundle_dir, const Embeddings& embeddings,
                                        const DatasetReader& data, const IkRefineOptions& options,
                                        bool resume, const ProgressCallback& progress);

// f on every edge of the graph with the action f† assigns to it (co-training): an edge
// f† calls NOT_CONNECTED keeps its recorded action if it is a chain edge, else is skipped.
HeadTrainSummary TrainForwardKinematics(const std::string& bundle_dir, const Embeddings& embeddings,
                                        const ConnectivityGraph& graph, const FkTrainOptions& options,
                                        bool resume, const ProgressCallback& progress);

// One p+ per environment, regressing Dijkstra distances d_G from `sources` sampled
// nodes, re-sampled every `resample_every` steps: memory O(N · sources).
std::vector<HeadTrainSummary> TrainGeodesic(const std::string& bundle_dir, const Embeddings& embeddings,
                                            const ConnectivityGraph& graph,
                                            const GeodesicTrainOptions& options, bool resume,
                                            const ProgressCallback& progress);

}  // namespace o4a::learn
