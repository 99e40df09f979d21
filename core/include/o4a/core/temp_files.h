#pragma once
// In-progress output files ("<path>.partial"), removed when SIGINT or SIGTERM ends the run,
// so an interrupted command leaves nothing half-written behind. The registry is a fixed
// table so that the signal handler only reads memory and calls unlink (async-signal-safe).
#include <string>

namespace o4a {

// Installs the SIGINT/SIGTERM handler: unlink every registered file, then die of the same
// signal (exit status 130 / 143 in a shell). Call once, from main().
void InstallTempFileCleanup();

// Registers `path` for the lifetime of the guard (or until Release()). Paths beyond the
// table's size (64 at once) or its length (4 KiB) are simply not cleaned up.
class TempFileGuard {
 public:
  explicit TempFileGuard(const std::string& path);
  ~TempFileGuard();
  TempFileGuard(const TempFileGuard&) = delete;
  TempFileGuard& operator=(const TempFileGuard&) = delete;

  // Forget the file (it was renamed into place or removed).
  void Release();

 private:
  int slot_ = -1;
};

}  // namespace o4a
