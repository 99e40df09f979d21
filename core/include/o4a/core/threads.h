#pragma once
// The `--threads` convention shared by every command: n > 0 threads, n <= 0 all cores.
#include <algorithm>
#include <thread>

namespace o4a {

inline int ThreadsOrAllCores(int n) {
  return n > 0 ? n : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace o4a
