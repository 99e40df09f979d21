#pragma once
// f, the forward kinematics head (paper §III-C): the embedding one action on. Private to learn/src.
#include <torch/torch.h>

#include "mlp.h"
#include "o4a/learn/options.h"

namespace o4a::learn {

// f: x' = x + MLP([x, one_hot(a)]) (residual, as the authors' code).
struct FkNetImpl : torch::nn::Module {
  explicit FkNetImpl(const ModelOptions& o);
  torch::Tensor forward(torch::Tensor x, torch::Tensor actions);  // actions: int64 [B] in 0..3
  Mlp mlp{nullptr};
};
TORCH_MODULE(FkNet);

}  // namespace o4a::learn
