#include "report_files.h"

#include <cstdio>
#include <fstream>

#include "app_context.h"
#include "o4a/core/errors.h"

namespace o4a::app {

void WriteTextAtomically(const std::string& path, const std::string& text) {
  EnsureParentDir(path);
  const std::string partial = path + ".partial";
  {
    std::ofstream out(partial);
    if (!out) throw InputError(path, "", "cannot open for writing");
    out << text;
    if (!out) throw InputError(path, "", "write failed (disk full?)");
  }
  if (std::rename(partial.c_str(), path.c_str()) != 0)
    throw InputError(path, "", "cannot rename the finished file");
}

void WriteJson(const std::string& path, const nlohmann::json& json) {
  WriteTextAtomically(path, json.dump(2) + "\n");
}

}  // namespace o4a::app
