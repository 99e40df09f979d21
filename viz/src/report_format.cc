#include "o4a/viz/report_format.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace o4a::viz {

std::string Fmt(double v, int digits) {
  if (!std::isfinite(v)) return "n/a";
  char text[64];
  std::snprintf(text, sizeof text, "%.*g", digits, v);
  return text;
}

nlohmann::json Number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

const nlohmann::json& Member(const nlohmann::json& j, const char* key) {
  static const nlohmann::json kEmpty = nlohmann::json::object();
  return j.is_object() && j.contains(key) ? j[key] : kEmpty;
}

double ReadNumber(const nlohmann::json& j, const char* key) {
  const auto& v = Member(j, key);
  return v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace o4a::viz
