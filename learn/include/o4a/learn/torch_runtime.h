#pragma once
// libtorch runtime settings, behind a torch-free header.
#include <string>

#include "o4a/learn/options.h"

namespace o4a::learn {

std::string TorchVersion();
// libtorch starts with one intra-op thread on this Debian build; the CLI's --threads
// (default: all cores) sets it here. n <= 0 means all cores. It also gives BLAS one thread:
// OpenBLAS keeps its own pool, which torch's parallel regions (convolutions split over the batch)
// oversubscribe — train local measured 3.7 steps/s with 2 BLAS threads, 6.4 with 1.
void SetTorchThreads(int n);
int TorchThreads();
// BLAS threads for code whose time is one large GEMM at a time (the graph builder's scoring).
// n <= 0 means all cores; a no-op when the BLAS is not OpenBLAS.
void SetBlasThreads(int n);
// auto (bfloat16 where the CPU has AVX512-BF16, where oneDNN's bfloat16 matrix products are
// about 3× faster: `o4a_heads_bench` ik_pairs), float32 or bfloat16 (refused, naming `key`,
// on a CPU without it): whether to compute in bfloat16.
bool UseBFloat16(Precision precision, const std::string& key);
// While alive and enabled, matrix products and convolutions run in bfloat16 (torch's CPU
// autocast); weights, gradients and optimiser state stay float32.
class BFloat16Autocast {
 public:
  explicit BFloat16Autocast(bool enabled);
  ~BFloat16Autocast();
  BFloat16Autocast(const BFloat16Autocast&) = delete;
  BFloat16Autocast& operator=(const BFloat16Autocast&) = delete;

 private:
  bool enabled_;
};
// Keeps large freed blocks in the heap (training allocates the same sizes every step).
void TuneAllocatorForTraining();

}  // namespace o4a::learn
