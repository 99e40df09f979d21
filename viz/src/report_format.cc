#include "o4a/viz/report_format.h"

#include <cmath>
#include <cstdio>

namespace o4a::viz {

std::string Fmt(double v, int digits) {
  if (!std::isfinite(v)) return "n/a";
  char text[64];
  std::snprintf(text, sizeof text, "%.*g", digits, v);
  return text;
}

nlohmann::json Number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace o4a::viz
