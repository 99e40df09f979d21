#include "o4a/core/errors.h"

#include <cstdio>
#include <cstdlib>

namespace o4a {

namespace {
std::string Compose(const std::string& source, const std::string& field, const std::string& problem) {
  std::string text = source;
  if (!field.empty()) text += " [" + field + "]";
  return text + ": " + problem;
}
}  // namespace

InputError::InputError(std::string source, std::string field, const std::string& problem)
    : std::runtime_error(Compose(source, field, problem)),
      source_(std::move(source)),
      field_(std::move(field)) {}

IoError::IoError(std::string path, std::string field, const std::string& problem)
    : std::runtime_error(Compose(path, field, problem)), path_(std::move(path)), field_(std::move(field)) {}

void AssertionFailed(const char* expr, const char* file, int line, const std::string& message) {
  std::fprintf(stderr, "o4a internal error at %s:%d: check '%s' failed: %s\n", file, line, expr,
               message.c_str());
  std::abort();
}

}  // namespace o4a
