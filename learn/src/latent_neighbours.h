#pragma once
// Pairs of frames that h puts within a latent radius, found with a k-d tree (nanoflann): the
// graph builder's candidates, and the cross-trajectory pairs the registration labels.
#include <cstdint>
#include <functional>

#include "o4a/core/embeddings_file.h"

namespace o4a::learn {

// Calls visit(i, j) for every ordered pair i != j of rows in [begin, end) with
// ‖x_i − x_j‖ < radius, i ascending (j in the k-d tree's order).
void ForEachPairWithin(const Embeddings& e, std::int64_t begin, std::int64_t end, double radius,
                       const std::function<void(std::int64_t i, std::int64_t j)>& visit,
                       const std::function<void(std::int64_t done)>& after_row = {});

}  // namespace o4a::learn
