#pragma once
// The evaluation setup (OMPL's SimpleSetup, for navigation): what the methods share on one
// environment, a fresh policy of each method, and the runner that plays episodes on parallel
// environments. It works against the Environment interface: the caller supplies environments
// (apps wires in the simulator), and the files are read at the caller's edge.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "o4a/core/connectivity_graph.h"
#include "o4a/core/embeddings_file.h"
#include "o4a/core/environment.h"
#include "o4a/core/environment_slice.h"
#include "o4a/navigator/baselines.h"
#include "o4a/navigator/evaluation.h"
#include "o4a/navigator/graph_attractor.h"
#include "o4a/navigator/latent_model.h"
#include "o4a/navigator/methods.h"

namespace o4a {
class Config;
}

namespace o4a::nav {

// Everything the methods of one environment share, built once for every episode.
struct EvaluationEnvironment {
  std::string map;  // as the user named it
  std::string env;  // the bundle's and the dataset's name for it
  // A fresh environment for each worker thread, all alike.
  std::function<std::unique_ptr<Environment>()> make_environment;
  double forward_step_m = 0.25;  // the environment's actions, for the ground-truth controllers
  double rotate_step_deg = 15.0;
  std::shared_ptr<const LatentModel> latent;
  std::shared_ptr<const PlanGraph> plan;                  // the environment's nodes only; graph methods
  std::shared_ptr<const AttractorGraph> attractor_graph;  // o4a_graph's
  std::vector<Pose2> frame_poses;  // the dataset's true poses of the environment, when given
};

// What the graph methods among `methods` read: the nodes `nodes` of `graph` and of
// `embeddings` (numbered alike), renumbered from 0. `node_positions`, the nodes' true
// positions, are for ving_oracle's controller (empty without it).
void AttachGraph(const ConnectivityGraph& graph, const Embeddings& embeddings, NodeRange nodes,
                 std::vector<Point2> node_positions, const std::vector<Method>& methods, const Config& config,
                 EvaluationEnvironment* environment);

// A fresh policy of `method` on `environment` (`seed`: the random walk's draws). InputError
// when a graph method finds no graph attached.
std::unique_ptr<Policy> MakePolicy(Method method, const EvaluationEnvironment& environment,
                                   const Config& config, std::uint64_t seed);

// Called after each episode, one call at a time: the episodes done so far and their successes.
using EpisodeProgress = std::function<void(int done, int successes)>;

// Plays `episodes` with a fresh policy each (episode i with seed + i) on `threads`
// environments in parallel; the results in the episodes' order. The first failure stops the
// workers and is rethrown.
std::vector<EpisodeResult> RunEpisodes(const EvaluationEnvironment& environment, Method method,
                                       const Config& config, const std::vector<EpisodeSpec>& episodes,
                                       const EpisodeOptions& options, int threads, std::uint64_t seed,
                                       const EpisodeProgress& progress = {});

}  // namespace o4a::nav
