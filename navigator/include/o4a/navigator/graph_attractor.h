#pragma once
// O4A's potential with the attractor read off the connectivity graph instead of p+ (o4a's
// variant, method `o4a_graph`; not the paper's graph-free O4A): d_G from a candidate's nearest
// node by d_h to the goal's nearest node — what a p+ that fitted its graph perfectly would give.
// It needs the graph and its node embeddings at run time, as SPTM and ViNG do. Closures that f†
// names a motion for weigh `motion_closure_factor` times their d_h: two in five are near misses
// and its STOP closures nearly all right (BENCHMARKS.md), so d_G keeps to the chain and the
// STOP closures where it can. d_G is averaged over the candidate's `neighbours` nearest nodes:
// one node's d_G is as noisy as the view's localisation.
#include <cstdint>
#include <memory>
#include <vector>

#include "o4a/navigator/baselines.h"
#include "o4a/navigator/latent_model.h"

namespace o4a::nav {

// The plan graph turned around with the attractor's weights, built once per map.
struct AttractorGraph {
  std::shared_ptr<const PlanGraph> plan;
  ConnectivityGraph reversed;
  int neighbours = 1;
};
// InputError when the factor is below 1 or neighbours below 1.
std::shared_ptr<const AttractorGraph> MakeAttractorGraph(std::shared_ptr<const PlanGraph> plan,
                                                         double motion_closure_factor, int neighbours = 1);

// The base model with its Attractor replaced; everything else is the base's. Keeps d_G to the
// last goal it saw (one Dijkstra per goal): one instance per navigator, not shared by threads.
class GraphAttractorModel : public LatentModel {
 public:
  GraphAttractorModel(std::shared_ptr<const LatentModel> base, std::shared_ptr<const AttractorGraph> graph);
  int dim() const override { return base_->dim(); }
  Embedding Embed(const Image& front, const Image& back) const override { return base_->Embed(front, back); }
  void Forward(const Embedding& x, const std::vector<std::int8_t>& actions,
               std::vector<float>* out) const override {
    base_->Forward(x, actions, out);
  }
  // The mean d_G(node, nearest node of the goal) over the nearest nodes of x_k; nodes that
  // cannot reach the goal's node count twice the largest finite d_G, plus one.
  void Attractor(const float* xs, int count, const Embedding& goal, float* out) const override;
  std::vector<float> IkLogits(const Embedding& x, const Embedding& y) const override {
    return base_->IkLogits(x, y);
  }
  double StepDistance() const override { return base_->StepDistance(); }

 private:
  std::shared_ptr<const LatentModel> base_;
  std::shared_ptr<const AttractorGraph> graph_;
  mutable Embedding goal_;
  mutable std::vector<float> to_goal_;
  mutable float unreachable_ = 0;
};

}  // namespace o4a::nav
