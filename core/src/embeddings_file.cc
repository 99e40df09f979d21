#include "o4a/core/embeddings_file.h"

#include <cmath>

#include "o4a/core/errors.h"
#include "o4a/core/hdf5_file.h"

namespace o4a {

namespace {
constexpr const char* kFormat = "o4a.embeddings";
constexpr std::int64_t kVersion = 1;
}  // namespace

void WriteEmbeddings(const Embeddings& e, const std::string& path, const std::string& config_yaml) {
  O4A_CHECK(e.values.size() == static_cast<size_t>(e.num * e.dim), "embedding size");
  O4A_CHECK(e.env_offsets.size() == e.env_names.size() + 1, "env offsets");
  WriteH5Atomically(path, [&](H5File& f) {
    f.WriteAttribute("/", "format", std::string(kFormat));
    f.WriteAttribute("/", "format_version", kVersion);
    f.WriteAttribute("/", "config", config_yaml);
    std::string names;
    for (size_t i = 0; i < e.env_names.size(); ++i) names += (i ? "," : "") + e.env_names[i];
    f.WriteAttribute("/", "environments", names);
    f.Write<float>("/embeddings", {e.num, e.dim}, e.values.data(), H5File::WriteOptions{});
    f.Write<std::int64_t>("/env_offsets", {static_cast<std::int64_t>(e.env_offsets.size())}, e.env_offsets);
  });
}

Embeddings ReadEmbeddings(const std::string& path) {
  const H5File f = H5File::OpenRead(path);
  if (!f.HasAttribute("/", "format") || f.ReadStringAttribute("/", "format") != kFormat)
    throw InputError(path, "/@format", "not an o4a embeddings file");
  if (f.ReadIntAttribute("/", "format_version") != kVersion)
    throw InputError(path, "/@format_version", "unsupported embeddings version");
  Embeddings e;
  std::vector<std::int64_t> dims;
  e.values = f.Read<float>("/embeddings", &dims);
  if (dims.size() != 2 || dims[0] <= 0 || dims[1] <= 0)
    throw InputError(path, "/embeddings", "expected shape [N,D]");
  e.num = dims[0];
  e.dim = dims[1];
  for (size_t i = 0; i < e.values.size(); ++i)
    if (!std::isfinite(e.values[i]))
      throw InputError(path, "/embeddings", "non-finite value in row " + std::to_string(i / e.dim));
  e.env_offsets = f.Read<std::int64_t>("/env_offsets", nullptr);
  const std::string names = f.ReadStringAttribute("/", "environments");
  size_t pos = 0;
  while (true) {
    const size_t comma = names.find(',', pos);
    e.env_names.push_back(names.substr(pos, comma - pos));
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  if (e.env_offsets.size() != e.env_names.size() + 1 || e.env_offsets.front() != 0 ||
      e.env_offsets.back() != e.num)
    throw InputError(path, "/env_offsets",
                     "must start at 0, end at N and have one entry per environment plus one");
  for (size_t i = 1; i < e.env_offsets.size(); ++i)
    if (e.env_offsets[i] < e.env_offsets[i - 1]) throw InputError(path, "/env_offsets", "must not decrease");
  return e;
}

}  // namespace o4a
