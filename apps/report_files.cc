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

}  // namespace o4a::app
