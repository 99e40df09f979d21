#pragma once
// h, the local backbone (paper §III-C, Fig. 2): one CNN encoder shared by the front and back
// cameras, their features fused by five Conv1d layers, then linear to the n-dim embedding x.
// Private to learn/src: public headers stay torch-free.
#include <torch/torch.h>

#include "o4a/learn/options.h"

namespace o4a::learn {

// Uint8 images [B, H, W, 3] → float [B, 3, H, W] centred on zero.
torch::Tensor ImagesToTensor(const torch::Tensor& uint8_bhwc);

struct BackboneNetImpl : torch::nn::Module {
  explicit BackboneNetImpl(const ModelOptions& o);
  torch::Tensor forward(torch::Tensor front, torch::Tensor back);  // float [B,3,H,W] each
  // The same on the front views then the back views in one batch, float [2B,3,H,W].
  torch::Tensor ForwardViews(torch::Tensor views);
  torch::Tensor Encode(torch::Tensor images);
  torch::nn::Sequential encoder{nullptr};
  torch::nn::Linear encoder_out{nullptr};
  torch::nn::Sequential fusion{nullptr};
  torch::nn::Linear out{nullptr};
  int feature_dim;
};
TORCH_MODULE(BackboneNet);

}  // namespace o4a::learn
