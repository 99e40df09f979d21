#include "report_files.h"

#include <cstdio>
#include <fstream>

#include "app_context.h"
#include "o4a/core/atomic_write.h"

namespace o4a::app {

void WriteTextAtomically(const std::string& path, const std::string& text) {
  EnsureParentDir(path);
  WriteFileAtomically(path, text);
}

void WriteJson(const std::string& path, const nlohmann::json& json) {
  WriteTextAtomically(path, json.dump(2) + "\n");
}

bool JsonIsValid(const std::string& path) {
  std::ifstream in(path);
  if (!in) return false;
  try {
    return !nlohmann::json::parse(in).is_discarded();
  } catch (const nlohmann::json::exception&) {
    return false;
  }
}

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

}  // namespace o4a::app
