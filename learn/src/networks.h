#pragma once
// The four learned modules of O4A (paper Fig. 2) as libtorch modules. Private to
// learn/src: public headers stay torch-free.
#include <torch/torch.h>

#include "o4a/learn/options.h"
#include "o4a/core/ik_class.h"

namespace o4a::learn {

// Uint8 images [B, H, W, 3] → float [B, 3, H, W] centred on zero.
torch::Tensor ImagesToTensor(const torch::Tensor& uint8_bhwc);

// A plain MLP: Linear-ReLU-…-Linear.
struct MlpImpl : torch::nn::Module {
  MlpImpl(const std::vector<int>& sizes);
  torch::Tensor forward(torch::Tensor x);
  std::vector<torch::nn::Linear> layers;
};
TORCH_MODULE(Mlp);

// h: one CNN encoder shared by both cameras, features fused by five Conv1d layers,
// then linear to the n-dim embedding.
struct BackboneNetImpl : torch::nn::Module {
  explicit BackboneNetImpl(const ModelOptions& o);
  torch::Tensor forward(torch::Tensor front, torch::Tensor back);  // float [B,3,H,W] each
  torch::Tensor Encode(torch::Tensor images);
  torch::nn::Sequential encoder{nullptr};
  torch::nn::Linear encoder_out{nullptr};
  torch::nn::Sequential fusion{nullptr};
  torch::nn::Linear out{nullptr};
  int feature_dim;
};
TORCH_MODULE(BackboneNet);

// f†: logits over NOT_CONNECTED, STOP, FORWARD, LEFT, RIGHT for the pair [x_i, x_j].
struct IkNetImpl : torch::nn::Module {
  explicit IkNetImpl(const ModelOptions& o);
  torch::Tensor forward(torch::Tensor xi, torch::Tensor xj);
  Mlp mlp{nullptr};
};
TORCH_MODULE(IkNet);

// f: x' = x + MLP([x, one_hot(a)]) (residual, as the authors' code).
struct FkNetImpl : torch::nn::Module {
  explicit FkNetImpl(const ModelOptions& o);
  torch::Tensor forward(torch::Tensor x, torch::Tensor actions);  // actions: int64 [B] in 0..3
  Mlp mlp{nullptr};
};
TORCH_MODULE(FkNet);

// p+: code g(x) per image and a head on g(x_t) − g(x_s) ending in ELU + 1 (non-negative),
// times a fixed scale.
struct GeodesicNetImpl : torch::nn::Module {
  explicit GeodesicNetImpl(const ModelOptions& o);
  torch::Tensor forward(torch::Tensor xs, torch::Tensor xt);
  torch::Tensor Code(torch::Tensor x);
  Mlp code{nullptr};
  Mlp head{nullptr};
  // Distances are regressed in units of `scale` (the mean training target), so the
  // head works near 1 whatever the graph's units; saved with the weights.
  torch::Tensor scale;
};
TORCH_MODULE(GeodesicNet);

}  // namespace o4a::learn
