#include "geodesic_regressor.h"

namespace o4a::learn {

GeodesicNetImpl::GeodesicNetImpl(const ModelOptions& o) {
  scale = register_buffer("scale", torch::ones({1}));
  code = register_module("code",
                         Mlp(std::vector<int>{o.embedding_dim, o.geo_hidden, o.geo_hidden, o.geo_code_dim}));
  head = register_module("head", Mlp(std::vector<int>{o.geo_code_dim, o.geo_hidden, o.geo_hidden, 1}));
}

torch::Tensor GeodesicNetImpl::Code(torch::Tensor x) { return code->forward(x); }

torch::Tensor GeodesicNetImpl::FromCodeDifference(torch::Tensor difference) {
  return (torch::elu(head->forward(difference)).squeeze(1) + 1.0) * scale;
}

torch::Tensor GeodesicNetImpl::forward(torch::Tensor xs, torch::Tensor xt) {
  return FromCodeDifference(Code(xt) - Code(xs));
}

}  // namespace o4a::learn
