#include "o4a/learn/torch_runtime.h"

#include <ATen/Parallel.h>
#include <torch/version.h>

#include <thread>

namespace o4a::learn {

std::string TorchVersion() { return TORCH_VERSION; }

void SetTorchThreads(int n) {
  if (n <= 0) n = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  at::set_num_threads(n);
}

int TorchThreads() { return at::get_num_threads(); }

}  // namespace o4a::learn
