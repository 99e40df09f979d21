#include "augmentation.h"

#include <ATen/Parallel.h>

#include <vector>

namespace o4a::learn {

Augmenter::Augmenter(int height, int width, std::uint64_t seed) {
  torch::manual_seed(static_cast<std::int64_t>(seed));
  bank_ = torch::randn({16, 3, height, width}) * 0.03;
  bank_hwc_ = bank_.permute({0, 2, 3, 1}).contiguous();
}

namespace {

// One camera's draws, in Apply's order.
struct Draws {
  std::vector<float> contrast, bright;
  std::vector<std::int64_t> noise;
  std::int64_t dx = 0, dy = 0;
};

Draws Draw(std::int64_t b, Rng& rng) {
  Draws d;
  d.contrast.resize(b);
  d.bright.resize(b);
  d.noise.resize(b);
  for (std::int64_t i = 0; i < b; ++i) {
    d.contrast[i] = static_cast<float>(rng.Uniform(0.8, 1.2));
    d.bright[i] = static_cast<float>(rng.Uniform(-0.1, 0.1));
    d.noise[i] = static_cast<std::int64_t>(rng.UniformInt(16));
  }
  // One random shift of up to 2 px for the whole batch keeps this cheap.
  d.dx = static_cast<std::int64_t>(rng.UniformInt(5)) - 2;
  d.dy = static_cast<std::int64_t>(rng.UniformInt(5)) - 2;
  return d;
}

}  // namespace

torch::Tensor Augmenter::Views(const torch::Tensor& images, const std::vector<std::int64_t>& frames,
                               Rng& rng) const {
  const auto b = static_cast<std::int64_t>(frames.size());
  const std::int64_t h = images.size(2), w = images.size(3), row = w * 3;
  const Draws cams[2] = {Draw(b, rng), Draw(b, rng)};
  // [2B, H, W, 3] is [2B, 3, H, W] in channels-last memory, as are the images and bank_hwc_.
  auto out = torch::empty({2 * b, h, w, 3});
  const auto src = images.contiguous();
  const std::uint8_t* pixels = src.data_ptr<std::uint8_t>();
  const float* bank = bank_hwc_.data_ptr<float>();
  float* dst = out.data_ptr<float>();
  at::parallel_for(0, 2 * b, 8, [&](std::int64_t first, std::int64_t last) {
    for (std::int64_t v = first; v < last; ++v) {
      const int camera = v < b ? 0 : 1;
      const std::int64_t i = v - camera * b;
      const Draws& d = cams[camera];
      const float c = d.contrast[i], br = d.bright[i];
      const std::uint8_t* image = pixels + (frames[i] * 2 + camera) * h * row;
      const float* noise = bank + d.noise[i] * h * row;
      const std::int64_t shift = ((d.dx % w) + w) % w * 3;  // torch::roll: out[x] = in[x - dx]
      for (std::int64_t y = 0; y < h; ++y) {
        const std::int64_t sy = ((y - d.dy) % h + h) % h;
        const std::uint8_t* in = image + sy * row;
        const float* n = noise + sy * row;
        float* o = dst + (v * h + y) * row;
        // Two contiguous runs: out[shift, row) from in[0, row - shift), out[0, shift) from the rest.
        for (std::int64_t k = 0; k < row - shift; ++k)
          o[shift + k] = ((in[k] / 255.0f - 0.5f) * c + br) + n[k];
        for (std::int64_t k = row - shift; k < row; ++k)
          o[k - (row - shift)] = ((in[k] / 255.0f - 0.5f) * c + br) + n[k];
      }
    }
  });
  return out.permute({0, 3, 1, 2});
}

torch::Tensor Augmenter::Apply(torch::Tensor x, Rng& rng) const {
  const auto b = x.size(0);
  Draws d = Draw(b, rng);
  const auto c = torch::from_blob(d.contrast.data(), {b, 1, 1, 1}).clone();
  const auto br = torch::from_blob(d.bright.data(), {b, 1, 1, 1}).clone();
  const auto idx = torch::from_blob(d.noise.data(), {b}, torch::kInt64).clone();
  x = x * c + br + bank_.index_select(0, idx);
  return torch::roll(x, {d.dy, d.dx}, {2, 3});
}

}  // namespace o4a::learn
