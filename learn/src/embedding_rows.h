#pragma once
// Rows of cached embeddings as a tensor (a copy), for the trainers of heads on embeddings.
#include <torch/torch.h>

#include <cstdint>
#include <vector>

#include "o4a/core/embeddings_file.h"

namespace o4a::learn {

inline torch::Tensor EmbeddingRows(const Embeddings& e, const std::vector<std::int64_t>& idx) {
  const auto all = torch::from_blob(const_cast<float*>(e.values.data()), {e.num, e.dim}, torch::kFloat32);
  return all.index_select(0, torch::from_blob(const_cast<std::int64_t*>(idx.data()),
                                              {static_cast<std::int64_t>(idx.size())}, torch::kInt64));
}

}  // namespace o4a::learn
