// The manifest's SHA-256 is the standard one: the digests `sha256sum` prints.
#include "o4a/core/file_hash.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "o4a/core/errors.h"
#include "test_util.h"

namespace o4a {
namespace {

TEST(Sha256OfFile, MatchesTheStandardDigests) {
  const std::string dir = test::TempDir() + "/file_hash";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/empty", std::ios::binary).flush();
  std::ofstream(dir + "/abc", std::ios::binary) << "abc";
  EXPECT_EQ(Sha256OfFile(dir + "/empty"), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(Sha256OfFile(dir + "/abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  // Larger than the read buffer: a million 'a's (FIPS 180-2's third test vector).
  std::ofstream(dir + "/million", std::ios::binary) << std::string(1000000, 'a');
  EXPECT_EQ(Sha256OfFile(dir + "/million"),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  EXPECT_THROW(Sha256OfFile(dir + "/missing"), IoError);
}

}  // namespace
}  // namespace o4a
