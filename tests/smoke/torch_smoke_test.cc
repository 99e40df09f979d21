// libtorch is found and linked: autograd on a tiny least-squares problem, the thread setting
// the CLI's --threads uses, and the BLAS its matmuls run on when Ceres is linked beside it.
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <climits>
#include <cstdlib>
#include <string>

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

// Torch's threads come with one BLAS thread (OpenBLAS's pool would oversubscribe them); the
// graph builder asks for more.
TEST(TorchSmoke, BlasGetsOneThreadUnlessAskedForMore) {
  using GetThreads = int (*)();
  const auto get = reinterpret_cast<GetThreads>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
  ASSERT_NE(get, nullptr) << "the BLAS is not OpenBLAS";
  o4a::learn::SetBlasThreads(2);
  o4a::learn::SetTorchThreads(2);
  EXPECT_EQ(get(), 1);
  o4a::learn::SetBlasThreads(2);
  EXPECT_EQ(get(), 2);
}
// Debian's Ceres names ATLAS's libf77blas in its link interface; when it reaches a binary, its
// sgemm_ takes every torch matmul (2-3x slower). cmake/O4aDependencies.cmake strips it.
TEST(TorchSmoke, MatmulsDoNotRunOnAtlas) {
  void* sgemm = dlsym(RTLD_DEFAULT, "sgemm_");
  ASSERT_NE(sgemm, nullptr);
  Dl_info info{};
  ASSERT_NE(dladdr(sgemm, &info), 0);
  char resolved[PATH_MAX];
  const std::string library = realpath(info.dli_fname, resolved) ? resolved : info.dli_fname;
  EXPECT_EQ(library.find("atlas"), std::string::npos) << library;
  EXPECT_EQ(library.find("f77blas"), std::string::npos) << library;
}
}  // namespace
