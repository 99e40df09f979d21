#pragma once
// How the reports print numbers: in Markdown to a few significant digits, in JSON finite or
// null (JSON has no NaN/Inf).
#include <nlohmann/json.hpp>
#include <string>

namespace o4a::viz {

// "12.3" with `digits` significant digits, "n/a" when not finite.
std::string Fmt(double v, int digits = 4);
// A finite number, or null.
nlohmann::json Number(double v);

// Reading a report back (the demo keeps a finished stage's JSON): j[key], or an empty object when
// j is not an object or lacks the key; the number at key, NaN (ReadNumber) or 0 (ReadInt) when it
// is missing or not a number.
const nlohmann::json& Member(const nlohmann::json& j, const char* key);
double ReadNumber(const nlohmann::json& j, const char* key);
template <typename Int>
Int ReadInt(const nlohmann::json& j, const char* key) {
  const auto& v = Member(j, key);
  return v.is_number() ? v.get<Int>() : Int{0};
}

}  // namespace o4a::viz
