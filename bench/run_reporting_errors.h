#pragma once
// A diagnostic tool's main: bad input (a missing file, a bundle of another shape) ends with
// its message and exit status 1 instead of an abort.
#include <cstdio>
#include <exception>

namespace o4a::bench {

inline int RunReportingErrors(int (*run)(int, char**), int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}

}  // namespace o4a::bench
