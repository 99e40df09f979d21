#pragma once
#include <string>

namespace o4a::navigator {
// Versions of the libraries the navigator links (NLopt tunes its thresholds).
std::string DependencyVersions();
}  // namespace o4a::navigator
