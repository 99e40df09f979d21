#pragma once
// The pipeline's report stages as functions, shared by their subcommands and by `o4a demo`.
#include <cstdint>
#include <string>
#include <vector>

#include "o4a/analysis/graph_audit.h"
#include "o4a/analysis/isomap.h"
#include "o4a/analysis/topology_check.h"
#include "o4a/core/config.h"
#include "o4a/core/dataset.h"
#include "o4a/viz/audit_report.h"
#include "o4a/viz/navigation_report.h"
#include "o4a/viz/topology_report.h"

namespace o4a::app {

// o4a train all: local, embed, ik, graph, fk, geodesic into `bundle`. With keep_completed, a
// stage whose output is in the bundle and reads back is kept, and interrupted stages
// continue from their checkpoints.
void RunTrainingStages(const DatasetReader& data, const Config& config, const std::string& bundle,
                       int threads, bool keep_completed);

// o4a audit graph
struct AuditRequest {
  std::string graph, data, map, out;
  analysis::GraphAuditOptions options;
  int image_pairs = 6;
};
viz::GraphAuditReport RunAuditGraph(const AuditRequest& request);

// o4a topology
struct TopologyRequest {
  std::string embeddings, bundle, data, map, out, env, graph;
  analysis::IsomapOptions isomap;
  analysis::TopologyCheckOptions check;
  bool refine = true;
  int quality_k = 10;
};
viz::TopologyReport RunTopology(const TopologyRequest& request);

// o4a navigate eval (and the settings calibrate shares)
struct NavigateRequest {
  std::string bundle, config, out, graph, embeddings, tuned, env, data;
  std::string methods = "o4a,random,sptm,ving,no_repulsor,no_attractor,oracle,o4a_graph";
  std::string method = "o4a";  // calibrate
  std::vector<std::string> maps, set;
  int episodes_per_bin = 20, max_steps = 500, threads = 0, budget = 20;
  int changes = 0;  // moved furniture: obstacles removed and added after the collection
  std::uint64_t seed = 1000;
  bool no_trace = false;
};
viz::NavigationReport RunNavigateEval(const NavigateRequest& request);

}  // namespace o4a::app
