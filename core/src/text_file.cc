#include "o4a/core/text_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "o4a/core/errors.h"

namespace o4a {

std::string ReadTextFile(const std::string& path, const std::string& what) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status))
    throw InputError(path, "", "cannot open " + what + " (no such file)");
  if (!std::filesystem::is_regular_file(status))
    throw InputError(path, "", "cannot read " + what + ": not a regular file");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  if (!in || !(text << in.rdbuf()) || in.bad()) throw InputError(path, "", "cannot read " + what);
  return text.str();
}

}  // namespace o4a
