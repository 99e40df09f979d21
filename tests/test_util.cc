#include "test_util.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

namespace o4a::test {

std::string TempDir() {
  const char* root = std::getenv("O4A_TEST_TMP");
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::filesystem::path dir = std::filesystem::path(root ? root : "/tmp/o4a_test") /
                              (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

BytePatcher::BytePatcher(const std::string& path)
    : file_(path, std::ios::binary | std::ios::in | std::ios::out) {}

char BytePatcher::Get(std::int64_t at) {
  char byte = 0;
  file_.seekg(at);
  file_.read(&byte, 1);
  return byte;
}

void BytePatcher::Put(std::int64_t at, char byte) {
  file_.seekp(at);
  file_.put(byte);
  file_.flush();
}

}  // namespace o4a::test
