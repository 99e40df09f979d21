// The training step's fused input (Augmenter::Views) against the torch operations it replaces.
#include "../../learn/src/augmentation.h"  // internal: h's training input

#include <gtest/gtest.h>

#include "../../learn/src/backbone.h"  // internal: ImagesToTensor

namespace o4a::learn {
namespace {

TEST(Augmenter, ViewsEqualTheTorchOperationsWithTheSameDraws) {
  constexpr std::int64_t kH = 12, kW = 16;
  torch::manual_seed(3);
  const auto images = torch::randint(0, 256, {6, 2, kH, kW, 3}, torch::kUInt8);
  const std::vector<std::int64_t> frames = {4, 0, 5, 4};
  const Augmenter augment(kH, kW, 7);
  for (std::uint64_t seed : {11, 12, 13}) {  // other shifts
    Rng fused(seed), reference(seed);
    const auto views = augment.Views(images, frames, fused);
    const auto idx = torch::tensor(frames, torch::kInt64);
    const auto front = augment.Apply(ImagesToTensor(images.index_select(0, idx).select(1, 0)), reference);
    const auto back = augment.Apply(ImagesToTensor(images.index_select(0, idx).select(1, 1)), reference);
    const auto expected = torch::cat({front, back});
    ASSERT_EQ(views.sizes(), expected.sizes());
    EXPECT_TRUE(views.is_contiguous(at::MemoryFormat::ChannelsLast));
    EXPECT_LT((views - expected).abs().max().item<float>(), 1e-6f) << "seed " << seed;
    EXPECT_EQ(fused.UniformInt(1000000), reference.UniformInt(1000000));  // the same draws were taken
  }
}

}  // namespace
}  // namespace o4a::learn
