#include "o4a/learn/torch_runtime.h"

#include <ATen/Parallel.h>
#include <torch/version.h>

#include <dlfcn.h>
#include <malloc.h>

#include <thread>

namespace o4a::learn {

std::string TorchVersion() { return TORCH_VERSION; }

void TuneAllocatorForTraining() {
  // glibc returns large blocks to the OS on every free, so each training step pays
  // for zeroing fresh pages (measured: 2/3 of the step time was system time). Keep
  // freed memory in the heap instead.
  mallopt(M_MMAP_MAX, 0);  // no mmap-backed blocks: they are unmapped again on free
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, 256 << 20);
}

namespace {
int AllCoresIfNotPositive(int n) { return n > 0 ? n : static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }
}  // namespace

void SetTorchThreads(int n) {
  at::set_num_threads(AllCoresIfNotPositive(n));
  SetBlasThreads(1);
}

void SetBlasThreads(int n) {
  // Looked up at run time: the BLAS is whatever Debian's alternatives point libblas.so.3 at.
  using SetThreads = void (*)(int);
  if (auto set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads")))
    set(AllCoresIfNotPositive(n));
}

int TorchThreads() { return at::get_num_threads(); }

}  // namespace o4a::learn
