#pragma once
// Error vocabulary (DESIGN.md convention 3): bad input from files or users is an
// InputError naming the file and the field; programmer errors are assertions.
#include <stdexcept>
#include <string>

namespace o4a {

class InputError : public std::runtime_error {
 public:
  // `source` is a file path (or "--flag" for command-line input); `field` names the
  // key, dataset or attribute at fault and may be empty.
  InputError(std::string source, std::string field, const std::string& problem);

  const std::string& source() const { return source_; }
  const std::string& field() const { return field_; }

 private:
  std::string source_;
  std::string field_;
};

// A file o4a could not write, create or move into place (disk full, no permission, missing
// folder): the input was fine, the system refused. `path` is the file, `field` may be empty.
class IoError : public std::runtime_error {
 public:
  IoError(std::string path, std::string field, const std::string& problem);

  const std::string& path() const { return path_; }
  const std::string& field() const { return field_; }

 private:
  std::string path_;
  std::string field_;
};

// A computation that cannot give a meaningful answer (NaN/Inf from a model, a geometric
// kernel's failed precondition): the input parsed, the numbers did not work out.
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

[[noreturn]] void AssertionFailed(const char* expr, const char* file, int line, const std::string& message);

}  // namespace o4a

// Programmer-error check that stays on in Release builds: these guard invariants
// whose violation would otherwise corrupt results silently.
#define O4A_CHECK(cond, msg)                                               \
  do {                                                                     \
    if (!(cond)) ::o4a::AssertionFailed(#cond, __FILE__, __LINE__, (msg)); \
  } while (0)
