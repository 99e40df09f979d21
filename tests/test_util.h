#pragma once
// Helpers shared by the tests.
#include <cstdint>
#include <fstream>
#include <string>

namespace o4a::test {

// An empty folder unique to the running test (under $O4A_TEST_TMP or /tmp).
std::string TempDir();

// A file's bytes rewritten one at a time, in place (rewriting a whole file per flip would make
// ext4 flush it on every close), for the tests that flip each byte of a file in turn.
class BytePatcher {
 public:
  explicit BytePatcher(const std::string& path);
  char Get(std::int64_t at);
  void Put(std::int64_t at, char byte);  // flushed, so that a reader opening the file sees it

 private:
  std::fstream file_;
};

}  // namespace o4a::test
