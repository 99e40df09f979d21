#include "o4a/learn/torch_runtime.h"

#include <ATen/Parallel.h>
#include <ATen/autocast_mode.h>
#include <dlfcn.h>
#include <malloc.h>
#include <torch/version.h>

#include "o4a/core/errors.h"
#include "o4a/core/threads.h"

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

void SetTorchThreads(int n) {
  at::set_num_threads(ThreadsOrAllCores(n));
  SetBlasThreads(1);
}

void SetBlasThreads(int n) {
  // Looked up at run time: the BLAS is whatever Debian's alternatives point libblas.so.3 at.
  using SetThreads = void (*)(int);
  if (auto set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads")))
    set(ThreadsOrAllCores(n));
}

int TorchThreads() { return at::get_num_threads(); }

bool UseBFloat16(Precision precision, const std::string& key) {
  if (precision == Precision::kFloat32) return false;
  __builtin_cpu_init();
  const bool supported = __builtin_cpu_supports("avx512bf16");
  if (precision == Precision::kBFloat16 && !supported)
    throw InputError(key, "",
                     "bfloat16 needs a CPU with AVX512-BF16; this one has none (use float32 or auto)");
  return supported;
}

BFloat16Autocast::BFloat16Autocast(bool enabled) : enabled_(enabled) {
  if (!enabled_) return;
  at::autocast::set_autocast_cpu_dtype(at::kBFloat16);
  at::autocast::set_cpu_enabled(true);
  at::autocast::increment_nesting();
}

BFloat16Autocast::~BFloat16Autocast() {
  if (!enabled_) return;
  if (at::autocast::decrement_nesting() == 0) at::autocast::clear_cache();
  at::autocast::set_cpu_enabled(false);
}

}  // namespace o4a::learn
