// Crash-safe outputs: whole-file writes go through a temp name, and registered temp files
// are removed when SIGTERM ends the process.
#include "o4a/core/temp_files.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "o4a/core/atomic_write.h"
#include "o4a/core/errors.h"
#include "test_util.h"

namespace o4a {
namespace {

namespace fs = std::filesystem;

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(AtomicWrite, WritesTheBytesAndLeavesNoPartial) {
  const std::string dir = test::TempDir();
  const std::string bytes("a\0b\nc", 5);
  WriteFileAtomically(dir + "/f.bin", bytes);
  EXPECT_EQ(ReadAll(dir + "/f.bin"), bytes);
  EXPECT_FALSE(fs::exists(dir + "/f.bin.partial"));
  WriteFileAtomically(dir + "/f.bin", "new");  // replaces
  EXPECT_EQ(ReadAll(dir + "/f.bin"), "new");
}

TEST(AtomicWrite, AnUnwritablePathIsAnIoErrorNamingIt) {
  const std::string dir = test::TempDir();
  try {
    WriteFileAtomically(dir + "/no_such_dir/f.txt", "x");
    FAIL() << "wrote into a missing folder";
  } catch (const IoError& e) {
    EXPECT_EQ(e.path(), dir + "/no_such_dir/f.txt");
  }
}

// A child registers two temp files and one it releases, then is killed: the registered
// ones are gone, the released one stays, and the child died of SIGTERM.
TEST(TempFiles, SigtermRemovesRegisteredFilesAndDiesOfTheSignal) {
  const std::string dir = test::TempDir();
  const std::string a = dir + "/a.partial", b = dir + "/b.partial", kept = dir + "/kept.partial";
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    InstallTempFileCleanup();
    for (const auto& p : {a, b, kept}) std::ofstream(p) << "half";
    TempFileGuard ga(a), gb(b), gk(kept);
    gk.Release();
    (void)!write(ready[1], "x", 1);
    for (;;) pause();
  }
  char c;
  ASSERT_EQ(read(ready[0], &c, 1), 1);
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGTERM);
  EXPECT_FALSE(fs::exists(a));
  EXPECT_FALSE(fs::exists(b));
  EXPECT_TRUE(fs::exists(kept));
}

}  // namespace
}  // namespace o4a
