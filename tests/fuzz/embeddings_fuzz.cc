// embeddings.h5 (ReadEmbeddings), and the rows the graph builder and the analyses take from it.
#include <cstdint>

#include "fuzz_support.h"
#include "h5_input.h"
#include "o4a/core/embeddings_file.h"
#include "valid_files.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const o4a::fuzz::H5Vocabulary vocab{
      {"/embeddings", "/env_offsets"},
      {{"/", "format"}, {"/", "format_version"}, {"/", "config"}, {"/", "environments"}},
      {"/embeddings", "/grp"}};
  static const std::string valid = [] {
    const std::string path = o4a::fuzz::TemplateDir() + "/valid.h5";
    o4a::fuzz::WriteValidEmbeddings(path);
    return path;
  }();
  const std::string path = o4a::fuzz::FreshDir() + "/embeddings.h5";
  o4a::fuzz::BuildH5Input(data, size, valid, vocab, path);
  o4a::fuzz::ExpectOnlyO4aErrors([&] {
    const auto e = o4a::ReadEmbeddings(path);
    // Every environment's rows, as the readers downstream index them.
    float sum = 0;
    for (std::size_t k = 0; k + 1 < e.env_offsets.size(); ++k)
      for (std::int64_t i = e.env_offsets[k]; i < e.env_offsets[k + 1]; ++i) sum += e.row(i)[e.dim - 1];
    (void)sum;
  });
  o4a::fuzz::CheckNothingLeftOpen();
  return 0;
}
