#pragma once
// A plain MLP (Linear-ReLU-…-Linear), the body of O4A's heads f†, f and p+. Private to learn/src.
#include <torch/torch.h>

#include <vector>

namespace o4a::learn {

// A plain MLP: Linear-ReLU-…-Linear.
struct MlpImpl : torch::nn::Module {
  MlpImpl(const std::vector<int>& sizes);
  torch::Tensor forward(torch::Tensor x);
  std::vector<torch::nn::Linear> layers;
};
TORCH_MODULE(Mlp);

}  // namespace o4a::learn
