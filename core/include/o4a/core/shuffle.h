#pragma once
// Shuffling with the project's Rng: Fisher–Yates, so a seed gives the same permutation on every
// platform (std::shuffle's algorithm is implementation-defined).
#include <cstddef>
#include <utility>
#include <vector>

#include "o4a/core/rng.h"

namespace o4a {

template <typename T>
void Shuffle(Rng* rng, std::vector<T>* values) {
  for (std::size_t i = values->size(); i > 1; --i)
    std::swap((*values)[i - 1], (*values)[static_cast<std::size_t>(rng->UniformInt(i))]);
}

}  // namespace o4a
