#pragma once
// Writing and reading back report files: text written atomically (temp file, rename) so a crash never leaves
// a half report, and JSON with non-finite numbers as null.
#include <nlohmann/json.hpp>
#include <string>

#include "o4a/viz/report_format.h"

namespace o4a::app {

void WriteTextAtomically(const std::string& path, const std::string& text);
void WriteJson(const std::string& path, const nlohmann::json& json);
// A stage's report is complete when it exists and parses (checked, not assumed).
bool JsonIsValid(const std::string& path);
nlohmann::json ReadJson(const std::string& path);
using viz::Fmt;
using viz::Number;

}  // namespace o4a::app
