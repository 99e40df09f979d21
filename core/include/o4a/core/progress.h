#pragma once
// Progress reporting for long loops (DESIGN.md convention 6). Algorithms take a
// ProgressCallback; the CLI renders it as a bar with rate and ETA.
#include <chrono>
#include <cstdint>
#include <functional>
#include <ostream>
#include <string>

namespace o4a {

// Called with (done, total, extra text such as a running loss). Returns false to cancel.
using ProgressCallback = std::function<bool(std::int64_t done, std::int64_t total, const std::string& extra)>;

// A single-line bar on a terminal ("\r" updates, ≤ 10 per second); on a pipe or a log
// file, one plain line every few seconds so CI logs stay readable.
class ProgressBar {
 public:
  ProgressBar(std::string label, std::ostream& out, bool is_terminal);
  ~ProgressBar();

  void Update(std::int64_t done, std::int64_t total, const std::string& extra = "");
  void Finish(const std::string& extra = "");
  ProgressCallback AsCallback();

  static std::string FormatDuration(double seconds);

 private:
  void Print(bool final_line);

  std::string label_;
  std::ostream& out_;
  bool is_terminal_;
  bool finished_ = false;
  std::int64_t done_ = 0;
  std::int64_t total_ = 0;
  std::string extra_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
};

// True when the given stream is an interactive terminal (stdout/stderr only).
bool IsTerminal(const std::ostream& stream);

}  // namespace o4a
