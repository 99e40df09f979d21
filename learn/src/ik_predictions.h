#pragma once
// f†'s predicted classes for pairs of cached embeddings, in batches, without gradient.
#include <torch/torch.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "embedding_rows.h"
#include "inverse_kinematics.h"

namespace o4a::learn {

inline std::vector<int> IkClasses(IkNet& ik, const Embeddings& e, const std::vector<std::int64_t>& from,
                                  const std::vector<std::int64_t>& to) {
  torch::NoGradGuard no_grad;
  const bool was_training = ik->is_training();
  ik->eval();
  std::vector<int> classes(from.size());
  constexpr size_t kBatch = 65536;
  for (size_t b = 0; b < from.size(); b += kBatch) {
    const size_t n = std::min(kBatch, from.size() - b);
    const std::vector<std::int64_t> f(from.begin() + b, from.begin() + b + n),
        t(to.begin() + b, to.begin() + b + n);
    const auto pred = ik->forward(EmbeddingRows(e, f), EmbeddingRows(e, t)).argmax(1).contiguous();
    const auto p = pred.accessor<std::int64_t, 1>();
    for (size_t k = 0; k < n; ++k) classes[b + k] = static_cast<int>(p[k]);
  }
  ik->train(was_training);
  return classes;
}

}  // namespace o4a::learn
