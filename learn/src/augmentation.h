#pragma once
// Image augmentation for training h: per-image brightness and contrast, additive noise from a
// fixed bank and a small shift, all drawn from the project's Rng so that a resumed run augments
// exactly as an uninterrupted one.
#include <torch/torch.h>

#include <cstdint>

#include "o4a/core/rng.h"

namespace o4a::learn {

class Augmenter {
 public:
  Augmenter(int height, int width, std::uint64_t seed);
  // x: float images [B, 3, H, W].
  torch::Tensor Apply(torch::Tensor x, Rng& rng) const;

 private:
  torch::Tensor bank_;  // [16, 3, H, W] noise images
};

}  // namespace o4a::learn
