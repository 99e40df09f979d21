#pragma once
// Rows as tensors: index tensors, and rows of cached embeddings for the trainers of heads.
#include <torch/torch.h>

#include <cstdint>
#include <vector>

#include "o4a/core/embeddings_file.h"

namespace o4a::learn {

// An index tensor of rows (a copy: it may outlive the vector in autograd).
inline torch::Tensor RowIndex(const std::vector<std::int64_t>& rows) {
  return torch::from_blob(const_cast<std::int64_t*>(rows.data()), {static_cast<std::int64_t>(rows.size())},
                          torch::kInt64)
      .clone();
}

// Rows `idx` of the embeddings (a copy).
inline torch::Tensor EmbeddingRows(const Embeddings& e, const std::vector<std::int64_t>& idx) {
  const auto all = torch::from_blob(const_cast<float*>(e.values.data()), {e.num, e.dim}, torch::kFloat32);
  return all.index_select(0, torch::from_blob(const_cast<std::int64_t*>(idx.data()),
                                              {static_cast<std::int64_t>(idx.size())}, torch::kInt64));
}

}  // namespace o4a::learn
