#pragma once
// p+, the geodesic regressor (paper §III-C, Eq. 3): the geodesic distance between two views, one
// regressor per environment. Private to learn/src.
#include <torch/torch.h>

#include "mlp.h"
#include "o4a/learn/options.h"

namespace o4a::learn {

// p+: code g(x) per image and a head on g(x_t) − g(x_s) ending in ELU + 1 (non-negative),
// times a fixed scale.
struct GeodesicNetImpl : torch::nn::Module {
  explicit GeodesicNetImpl(const ModelOptions& o);
  torch::Tensor forward(torch::Tensor xs, torch::Tensor xt);
  torch::Tensor Code(torch::Tensor x);
  // The distance from the codes' difference g(x_t) − g(x_s).
  torch::Tensor FromCodeDifference(torch::Tensor difference);
  Mlp code{nullptr};
  Mlp head{nullptr};
  // Distances are regressed in units of `scale` (the mean training target), so the
  // head works near 1 whatever the graph's units; saved with the weights.
  torch::Tensor scale;
};
TORCH_MODULE(GeodesicNet);

}  // namespace o4a::learn
