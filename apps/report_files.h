#pragma once
// Writing report files: text written atomically (temp file, rename) so a crash never leaves
// a half report, and JSON with non-finite numbers as null.
#include <string>

#include <nlohmann/json.hpp>

namespace o4a::app {

void WriteTextAtomically(const std::string& path, const std::string& text);
void WriteJson(const std::string& path, const nlohmann::json& json);
// A finite number, or null (JSON has no NaN/Inf).
nlohmann::json Number(double v);
// "12.3" with `digits` significant digits, "n/a" when not finite.
std::string Fmt(double v, int digits = 4);

}  // namespace o4a::app
