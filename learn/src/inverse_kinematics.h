#pragma once
// f†, the inverse kinematics head (paper §III-C): which action, if any, connects two views. Its
// classes are core's IkClass. Private to learn/src.
#include <torch/torch.h>

#include "mlp.h"
#include "o4a/core/ik_class.h"
#include "o4a/learn/options.h"

namespace o4a::learn {

// f†: logits over NOT_CONNECTED, STOP, FORWARD, LEFT, RIGHT for the pair [x_i, x_j].
struct IkNetImpl : torch::nn::Module {
  explicit IkNetImpl(const ModelOptions& o);
  torch::Tensor forward(torch::Tensor xi, torch::Tensor xj);
  Mlp mlp{nullptr};
};
TORCH_MODULE(IkNet);

}  // namespace o4a::learn
