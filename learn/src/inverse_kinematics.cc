#include "inverse_kinematics.h"

namespace o4a::learn {

IkNetImpl::IkNetImpl(const ModelOptions& o) {
  mlp = register_module("mlp", Mlp(std::vector<int>{2 * o.embedding_dim, o.ik_hidden, o.ik_hidden,
                                                    o.ik_hidden, kNumIkClasses}));
}

torch::Tensor IkNetImpl::forward(torch::Tensor xi, torch::Tensor xj) {
  return mlp->forward(torch::cat({xi, xj}, 1));
}

}  // namespace o4a::learn
