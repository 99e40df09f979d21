#pragma once
// Writes a whole file so that it appears complete or not at all: the bytes go to
// "<path>.partial" (registered for cleanup on SIGINT/SIGTERM), then a rename puts it in place.
#include <string>

namespace o4a {

// IoError naming `path` when the file cannot be written or moved into place.
void WriteFileAtomically(const std::string& path, const std::string& bytes);

}  // namespace o4a
