#include "augmentation.h"

#include <vector>

namespace o4a::learn {

Augmenter::Augmenter(int height, int width, std::uint64_t seed) {
  torch::manual_seed(static_cast<std::int64_t>(seed));
  bank_ = torch::randn({16, 3, height, width}) * 0.03;
}

torch::Tensor Augmenter::Apply(torch::Tensor x, Rng& rng) const {
  const auto b = x.size(0);
  std::vector<float> contrast(b), bright(b);
  std::vector<std::int64_t> noise(b);
  for (std::int64_t i = 0; i < b; ++i) {
    contrast[i] = static_cast<float>(rng.Uniform(0.8, 1.2));
    bright[i] = static_cast<float>(rng.Uniform(-0.1, 0.1));
    noise[i] = static_cast<std::int64_t>(rng.UniformInt(16));
  }
  const auto c = torch::from_blob(contrast.data(), {b, 1, 1, 1}).clone();
  const auto br = torch::from_blob(bright.data(), {b, 1, 1, 1}).clone();
  const auto idx = torch::from_blob(noise.data(), {b}, torch::kInt64).clone();
  x = x * c + br + bank_.index_select(0, idx);
  // One random shift of up to 2 px for the whole batch keeps this cheap.
  const auto dx = static_cast<std::int64_t>(rng.UniformInt(5)) - 2;
  const auto dy = static_cast<std::int64_t>(rng.UniformInt(5)) - 2;
  return torch::roll(x, {dy, dx}, {2, 3});
}

}  // namespace o4a::learn
