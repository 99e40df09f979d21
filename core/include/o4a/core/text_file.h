#pragma once
// A whole input file as text, for the parsers that take a string (YAML). Anything but a readable
// regular file is an InputError: yaml-cpp's LoadFile on a folder lets a std::ios_failure escape
// from the stream buffer, and on a FIFO or a terminal it would wait forever.
#include <string>

namespace o4a {

// `what` names the file in the error ("config file", "map YAML").
std::string ReadTextFile(const std::string& path, const std::string& what);

}  // namespace o4a
