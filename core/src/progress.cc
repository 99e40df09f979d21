#include "o4a/core/progress.h"

#include <unistd.h>

#include <cstdio>
#include <exception>
#include <iostream>

namespace o4a {

bool IsTerminal(const std::ostream& stream) {
  if (&stream == &std::cout) return isatty(STDOUT_FILENO);
  if (&stream == &std::cerr) return isatty(STDERR_FILENO);
  return false;
}

ProgressBar::ProgressBar(std::string label, std::ostream& out, bool is_terminal)
    : label_(std::move(label)),
      out_(out),
      is_terminal_(is_terminal),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

ProgressBar::~ProgressBar() {
  if (finished_ || done_ == 0) return;
  // Unwinding from an error: the error line says what happened, and the bar must not claim
  // 100 %. On a terminal, end the bar's line so the error starts on its own.
  if (std::uncaught_exceptions() > 0) {
    if (is_terminal_) out_ << "\n" << std::flush;
    return;
  }
  Finish();
}

std::string ProgressBar::FormatDuration(double seconds) {
  if (!(seconds >= 0.0) || seconds > 1e7) return "--:--";
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%02ld:%02ld", s / 60, s % 60);
  return buf;
}

void ProgressBar::Update(std::int64_t done, std::int64_t total, const std::string& extra) {
  done_ = done;
  total_ = total;
  extra_ = extra;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_print_).count();
  if (since < (is_terminal_ ? 0.1 : 5.0) || done >= total) return;  // Finish() prints the last line
  last_print_ = now;
  Print(false);
}

void ProgressBar::Finish(const std::string& extra) {
  if (finished_) return;
  if (!extra.empty()) extra_ = extra;
  if (total_ > 0) done_ = total_;
  finished_ = true;
  Print(true);
}

ProgressCallback ProgressBar::AsCallback() {
  return [this](std::int64_t done, std::int64_t total, const std::string& extra) {
    Update(done, total, extra);
    return true;
  };
}

void ProgressBar::Print(bool final_line) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(done_) / elapsed : 0.0;
  const double frac = total_ > 0 ? static_cast<double>(done_) / static_cast<double>(total_) : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total_ - done_) / rate : -1.0;
  constexpr int kWidth = 24;
  std::string bar(kWidth, ' ');
  for (int i = 0; i < static_cast<int>(frac * kWidth + 0.5) && i < kWidth; ++i) bar[i] = '#';
  char line[256];
  std::snprintf(
      line, sizeof line, "%-14s [%s] %3.0f%% %lld/%lld %.1f/s %s %s", label_.c_str(), bar.c_str(),
      100.0 * frac, static_cast<long long>(done_), static_cast<long long>(total_), rate,
      final_line ? ("in " + FormatDuration(elapsed)).c_str() : ("ETA " + FormatDuration(eta)).c_str(),
      extra_.c_str());
  if (is_terminal_) {
    out_ << "\r\033[K" << line;
    if (final_line) out_ << '\n';
  } else {
    out_ << line << '\n';
  }
  out_.flush();
}

}  // namespace o4a
