#pragma once
// Saving and loading torch modules with the project's error contract: files are
// written atomically, and a file that does not fit the module (wrong shapes, another
// format, truncated) is an InputError naming it.
#include <torch/torch.h>

#include <filesystem>
#include <string>

#include "o4a/core/errors.h"
#include "o4a/core/temp_files.h"

namespace o4a::learn {

template <typename ModuleHolder>
void SaveModule(const ModuleHolder& module, const std::string& path) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  const std::string tmp = path + ".partial";
  TempFileGuard guard(tmp);
  torch::save(module, tmp);
  std::filesystem::rename(tmp, path);
}

template <typename ModuleHolder>
void LoadModule(ModuleHolder& module, const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError(path, "", "module file missing");
  // torch::load replaces tensors whatever their shape: check against the module built
  // from bundle.yaml.
  std::vector<std::pair<std::string, std::vector<std::int64_t>>> expected;
  for (const auto& p : module->named_parameters()) expected.push_back({p.key(), p.value().sizes().vec()});
  try {
    torch::load(module, path);
  } catch (const c10::Error& e) {
    std::string what = e.what_without_backtrace();
    throw InputError(path, "",
                     "cannot load module (not a module file, or truncated): " + what.substr(0, 200));
  }
  const auto loaded = module->named_parameters();
  for (const auto& [name, sizes] : expected) {
    const auto* p = loaded.find(name);
    if (p == nullptr || p->sizes().vec() != sizes)
      throw InputError(path, name,
                       "weights do not match the shapes bundle.yaml describes (was it edited, or "
                       "mixed with another bundle?)");
  }
}

}  // namespace o4a::learn
