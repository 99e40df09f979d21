#include "o4a/navigator/graph_attractor.h"

#include <algorithm>
#include <cmath>

#include "o4a/core/errors.h"

namespace o4a::nav {

std::shared_ptr<const AttractorGraph> MakeAttractorGraph(std::shared_ptr<const PlanGraph> plan,
                                                         double motion_closure_factor, int neighbours) {
  if (!(motion_closure_factor >= 1))
    throw InputError("nav.graph_attractor_motion_factor", std::to_string(motion_closure_factor),
                     "must be >= 1");
  if (neighbours < 1)
    throw InputError("nav.graph_attractor_neighbours", std::to_string(neighbours), "must be >= 1");
  auto out = std::make_shared<AttractorGraph>();
  out->reversed = plan->graph->WithMotionClosuresWeighed(motion_closure_factor).Reversed();
  out->neighbours = neighbours;
  out->plan = std::move(plan);
  return out;
}

GraphAttractorModel::GraphAttractorModel(std::shared_ptr<const LatentModel> base,
                                         std::shared_ptr<const AttractorGraph> graph)
    : base_(std::move(base)), graph_(std::move(graph)) {
  if (graph_->plan->dim != base_->dim())
    throw InputError("graph", "nodes",
                     "the node embeddings have dimension " + std::to_string(graph_->plan->dim) +
                         ", the model " + std::to_string(base_->dim()));
}

void GraphAttractorModel::Attractor(const float* xs, int count, const Embedding& goal, float* out) const {
  if (goal != goal_) {
    goal_ = goal;
    to_goal_ = graph_->reversed.Dijkstra(graph_->plan->NearestNode(goal.data()));
    unreachable_ = 0;
    for (float v : to_goal_)
      if (std::isfinite(v)) unreachable_ = std::max(unreachable_, 2 * v + 1);
  }
  const auto near = graph_->plan->NearestNodesOfEach(xs, count, graph_->neighbours);
  const std::size_t per_point = near.size() / static_cast<std::size_t>(std::max(count, 1));
  for (int k = 0; k < count; ++k) {
    double sum = 0;
    for (std::size_t m = 0; m < per_point; ++m) {
      const std::int32_t u = near[static_cast<std::size_t>(k) * per_point + m];
      sum += std::isfinite(to_goal_[u]) ? to_goal_[u] : unreachable_;
    }
    out[k] = static_cast<float>(sum / static_cast<double>(per_point));
  }
}

}  // namespace o4a::nav
