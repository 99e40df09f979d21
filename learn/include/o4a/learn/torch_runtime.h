#pragma once
// libtorch runtime settings, behind a torch-free header.
#include <string>

namespace o4a::learn {

std::string TorchVersion();
// libtorch starts with one intra-op thread on this Debian build; the CLI's --threads
// (default: all cores) sets it here. n <= 0 means all cores.
void SetTorchThreads(int n);
int TorchThreads();
// Keeps large freed blocks in the heap (training allocates the same sizes every step).
void TuneAllocatorForTraining();

}  // namespace o4a::learn
