#include "mlp.h"

namespace o4a::learn {

namespace nn = torch::nn;

MlpImpl::MlpImpl(const std::vector<int>& sizes) {
  for (size_t i = 0; i + 1 < sizes.size(); ++i)
    layers.push_back(register_module("fc" + std::to_string(i), nn::Linear(sizes[i], sizes[i + 1])));
}

torch::Tensor MlpImpl::forward(torch::Tensor x) {
  for (size_t i = 0; i < layers.size(); ++i) {
    x = layers[i]->forward(x);
    if (i + 1 < layers.size()) x = torch::relu(x);
  }
  return x;
}

}  // namespace o4a::learn
