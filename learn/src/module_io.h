#pragma once
// Saving and loading torch modules with the project's error contract: files are
// written atomically, and a file that does not fit the module (wrong shapes, another
// format, truncated) is an InputError naming it.
#include <torch/torch.h>

#include <filesystem>
#include <string>

#include "o4a/core/errors.h"

namespace o4a::learn {

template <typename ModuleHolder>
void SaveModule(const ModuleHolder& module, const std::string& path) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  const std::string tmp = path + ".partial";
  torch::save(module, tmp);
  std::filesystem::rename(tmp, path);
}

template <typename ModuleHolder>
void LoadModule(ModuleHolder& module, const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError(path, "", "module file missing");
  try {
    torch::load(module, path);
  } catch (const c10::Error& e) {
    std::string what = e.what_without_backtrace();
    throw InputError(path, "", "cannot load module (wrong shapes or not a module file): " + what.substr(0, 300));
  }
}

}  // namespace o4a::learn
