// libtorch is found and linked: autograd on a tiny least-squares problem, and the
// thread setting the CLI's --threads uses.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include "o4a/learn/torch_runtime.h"

namespace {
TEST(TorchSmoke, GradientDescentFitsALine) {
  torch::manual_seed(0);
  const auto x = torch::linspace(-1, 1, 64).unsqueeze(1);
  const auto y = 3 * x - 0.5;
  torch::nn::Linear lin(1, 1);
  torch::optim::SGD opt(lin->parameters(), 0.5);
  for (int i = 0; i < 200; ++i) {
    opt.zero_grad();
    auto loss = torch::mse_loss(lin(x), y);
    loss.backward();
    opt.step();
  }
  EXPECT_NEAR(lin->weight.item<float>(), 3.0f, 1e-3);
  EXPECT_NEAR(lin->bias.item<float>(), -0.5f, 1e-3);
}

TEST(TorchSmoke, ThreadCountIsSettable) {
  o4a::learn::SetTorchThreads(2);
  EXPECT_EQ(o4a::learn::TorchThreads(), 2);
  EXPECT_FALSE(o4a::learn::TorchVersion().empty());
}
}  // namespace
