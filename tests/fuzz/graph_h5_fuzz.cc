// graph.h5 (ReadGraphH5), then the graph algorithms the audits and the navigator run on it.
#include <cstdint>

#include "fuzz_support.h"
#include "graph_checks.h"
#include "h5_input.h"
#include "o4a/core/connectivity_graph.h"
#include "valid_files.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const o4a::fuzz::H5Vocabulary vocab{
      {"/edges", "/weight", "/action", "/chain"},
      {{"/", "format"}, {"/", "format_version"}, {"/", "config"}, {"/", "num_nodes"}},
      {"/weight", "/edges"}};
  static const std::string valid = [] {
    const std::string path = o4a::fuzz::TemplateDir() + "/valid.h5";
    o4a::fuzz::WriteValidGraphH5(path);
    return path;
  }();
  const std::string path = o4a::fuzz::FreshDir() + "/graph.h5";
  o4a::fuzz::BuildH5Input(data, size, valid, vocab, path);
  o4a::fuzz::ExpectOnlyO4aErrors([&] { o4a::fuzz::UseGraph(o4a::ReadGraphH5(path)); });
  o4a::fuzz::CheckNothingLeftOpen();
  return 0;
}
