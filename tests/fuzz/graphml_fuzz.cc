// GraphML (ReadGraphML, o4a's and networkx's), then the graph algorithms run on it.
#include <cstdint>

#include "fuzz_support.h"
#include "graph_checks.h"
#include "o4a/core/connectivity_graph.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = o4a::fuzz::FreshDir() + "/graph.graphml";
  o4a::fuzz::WriteBytes(path, data, size);
  o4a::fuzz::ExpectOnlyO4aErrors([&] {
    bool has_chain = false;
    o4a::fuzz::UseGraph(o4a::ReadGraphFile(path, &has_chain));
  });
  return 0;
}
