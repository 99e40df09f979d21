#pragma once
// embeddings.h5: one embedding per dataset frame, in file order across environments.
#include <cstdint>
#include <string>
#include <vector>

namespace o4a {

struct Embeddings {
  std::int64_t num = 0;
  std::int64_t dim = 0;
  std::vector<float> values;  // num × dim, row-major
  std::vector<std::string> env_names;
  std::vector<std::int64_t> env_offsets;  // first row of each environment, plus num at the end
  const float* row(std::int64_t i) const { return values.data() + i * dim; }
};

void WriteEmbeddings(const Embeddings& e, const std::string& path, const std::string& config_yaml);
// Validates shape, offsets and finiteness (InputError naming the file).
Embeddings ReadEmbeddings(const std::string& path);

}  // namespace o4a
