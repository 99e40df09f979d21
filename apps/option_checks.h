#pragma once
// CLI11 validators for counts and amounts, with messages a user can act on (CLI11's own
// PositiveNumber prints its range as a 300-digit number). A count of 0 is an error rather
// than "use the config's value".
#include <CLI/CLI.hpp>
#include <cmath>
#include <string>

namespace o4a::app {

inline CLI::Validator IntegerAtLeast(long long least) {
  return CLI::Validator(
      [least](std::string& text) -> std::string {
        long long value = 0;
        if (!CLI::detail::lexical_cast(text, value) || value < least)
          return "expected an integer >= " + std::to_string(least) + ", got '" + text + "'";
        return {};
      },
      "INT>=" + std::to_string(least));
}

inline CLI::Validator PositiveCount() { return IntegerAtLeast(1); }
inline CLI::Validator NonNegativeCount() { return IntegerAtLeast(0); }

inline CLI::Validator NonNegativeAmount() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double value = 0.0;
        if (!CLI::detail::lexical_cast(text, value) || !std::isfinite(value) || value < 0)
          return "expected a finite number >= 0, got '" + text + "'";
        return {};
      },
      "NUMBER>=0");
}

inline CLI::Validator PositiveAmount() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double value = 0.0;
        if (!CLI::detail::lexical_cast(text, value) || !std::isfinite(value) || !(value > 0))
          return "expected a finite number > 0, got '" + text + "'";
        return {};
      },
      "NUMBER>0");
}

}  // namespace o4a::app
