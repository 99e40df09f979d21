#pragma once
// SHA-256 of a file's bytes, as `sha256sum` prints it: the model bundle's manifest.
#include <string>

namespace o4a {

// Lower-case hex digest; IoError when the file cannot be read.
std::string Sha256OfFile(const std::string& path);

}  // namespace o4a
