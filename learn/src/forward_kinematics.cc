#include "forward_kinematics.h"

namespace o4a::learn {

FkNetImpl::FkNetImpl(const ModelOptions& o) {
  mlp = register_module("mlp", Mlp(std::vector<int>{o.embedding_dim + 4, o.fk_hidden, o.fk_hidden,
                                                    o.fk_hidden, o.embedding_dim}));
}

torch::Tensor FkNetImpl::forward(torch::Tensor x, torch::Tensor actions) {
  const auto one_hot = torch::one_hot(actions, 4).to(torch::kFloat32);
  return x + mlp->forward(torch::cat({x, one_hot}, 1));
}

}  // namespace o4a::learn
