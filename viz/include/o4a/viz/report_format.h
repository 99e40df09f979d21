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

}  // namespace o4a::viz
