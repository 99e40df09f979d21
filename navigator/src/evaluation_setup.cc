#include "o4a/navigator/evaluation_setup.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#include "o4a/core/config.h"
#include "o4a/core/errors.h"
#include "o4a/navigator/navigator.h"

namespace o4a::nav {

void AttachGraph(const ConnectivityGraph& graph, const Embeddings& embeddings, NodeRange nodes,
                 std::vector<Point2> node_positions, const std::vector<Method>& methods, const Config& config,
                 EvaluationEnvironment* environment) {
  environment->plan = MakePlanGraph(std::make_shared<ConnectivityGraph>(SliceGraph(graph, nodes)),
                                    SliceRows(embeddings, nodes), static_cast<int>(embeddings.dim),
                                    std::move(node_positions));
  if (Includes(methods, Method::kO4aGraph))  // the only one reading d_G
    environment->attractor_graph =
        MakeAttractorGraph(environment->plan, config.GetDouble("nav.graph_attractor_motion_factor", 1.0),
                           static_cast<int>(config.GetInt("nav.graph_attractor_neighbours", 1)));
}

std::unique_ptr<Policy> MakePolicy(Method method, const EvaluationEnvironment& m, const Config& c,
                                   std::uint64_t seed) {
  const NavigatorOptions o = PotentialOptions(method, c);
  const std::string name = MethodName(method);
  switch (method) {
    case Method::kO4a:
    case Method::kNoRepulsor:
    case Method::kNoAttractor:
      return std::make_unique<Navigator>(m.latent, o, name);
    case Method::kO4aGraph:
      if (!m.attractor_graph)
        throw InputError("--graph", "", "o4a_graph needs the connectivity graph and the embeddings");
      return std::make_unique<Navigator>(std::make_shared<GraphAttractorModel>(m.latent, m.attractor_graph),
                                         o, name);
    case Method::kRandom:
      return std::make_unique<RandomPolicy>(seed, 1.0, o.collision);
    case Method::kSptm:
    case Method::kVing:
    case Method::kVingOracle:
    case Method::kOracle:
      break;
  }
  OraclePolicy::Options oracle;
  oracle.forward_step_m = m.forward_step_m;
  oracle.rotate_step_deg = m.rotate_step_deg;
  oracle.collision = o.collision;
  if (Spec(method).family == MethodFamily::kGraphPlanner) {
    if (!m.plan) throw InputError("--graph", "", name + " needs the connectivity graph and the embeddings");
    return std::make_unique<GraphPolicy>(m.latent, m.plan, GraphOptions(method, c), o.collision, oracle);
  }
  return std::make_unique<OraclePolicy>(oracle);
}

std::vector<EpisodeResult> RunEpisodes(const EvaluationEnvironment& environment, Method method,
                                       const Config& config, const std::vector<EpisodeSpec>& episodes,
                                       const EpisodeOptions& options, int threads, std::uint64_t seed,
                                       const EpisodeProgress& progress) {
  std::vector<EpisodeResult> results(episodes.size());
  std::atomic<std::size_t> next{0};
  int done = 0, successes = 0;  // under `mutex`
  std::mutex mutex;
  std::exception_ptr failure;
  auto worker = [&] {
    try {
      const std::unique_ptr<Environment> env = environment.make_environment();
      for (std::size_t i; (i = next++) < episodes.size();) {
        auto policy = MakePolicy(method, environment, config, seed + i);
        env->BeginEpisode(seed + i);
        results[i] = RunEpisode(*env, *policy, episodes[i], options);
        std::lock_guard<std::mutex> lock(mutex);
        ++done;
        successes += static_cast<int>(results[i].metrics.success);
        if (progress) progress(done, successes);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!failure) failure = std::current_exception();
      next = episodes.size();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, threads); ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  return results;
}

}  // namespace o4a::nav
