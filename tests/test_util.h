#pragma once
// Helpers shared by the tests.
#include <string>

namespace o4a::test {

// An empty folder unique to the running test (under $O4A_TEST_TMP or /tmp).
std::string TempDir();

}  // namespace o4a::test
