#pragma once
// Image augmentation for training h: per-image brightness and contrast, additive noise from a
// fixed bank and a small shift, all drawn from the project's Rng so that a resumed run augments
// exactly as an uninterrupted one.
#include <torch/torch.h>

#include <cstdint>
#include <vector>

#include "o4a/core/rng.h"

namespace o4a::learn {

class Augmenter {
 public:
  Augmenter(int height, int width, std::uint64_t seed);
  // x: float images [B, 3, H, W].
  torch::Tensor Apply(torch::Tensor x, Rng& rng) const;
  // The training step's input in one pass: of `frames` of `images` (uint8 [N, 2, H, W, 3]), the
  // front views then the back views, float [2B, 3, H, W] in channels-last memory, each camera's
  // equal to Apply(ImagesToTensor(…), rng) with the same draws (front first). Four passes over
  // the batch's pixels in torch had cost 9 % of a step.
  torch::Tensor Views(const torch::Tensor& images, const std::vector<std::int64_t>& frames, Rng& rng) const;

 private:
  torch::Tensor bank_;      // [16, 3, H, W] noise images
  torch::Tensor bank_hwc_;  // the same as [16, H, W, 3]
};

}  // namespace o4a::learn
