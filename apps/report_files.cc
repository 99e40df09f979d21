#include "report_files.h"

#include <cmath>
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
  if (std::rename(partial.c_str(), path.c_str()) != 0) throw InputError(path, "", "cannot rename the finished file");
}

void WriteJson(const std::string& path, const nlohmann::json& json) { WriteTextAtomically(path, json.dump(2) + "\n"); }

nlohmann::json Number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

std::string Fmt(double v, int digits) {
  if (!std::isfinite(v)) return "n/a";
  char text[64];
  std::snprintf(text, sizeof text, "%.*g", digits, v);
  return text;
}

}  // namespace o4a::app
