#include "fuzz_support.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace o4a::fuzz {

namespace fs = std::filesystem;

namespace {

// <tmp>/o4a_fuzz_<pid>/, removed when the process exits normally (libFuzzer's time limit).
const fs::path& ProcessRoot() {
  static const fs::path root = [] {
    const char* tmp = std::getenv("TMPDIR");
    const fs::path base = tmp && *tmp ? fs::path(tmp) : fs::exists("/dev/shm") ? "/dev/shm" : "/tmp";
    const fs::path d = base / ("o4a_fuzz_" + std::to_string(::getpid()));
    fs::create_directories(d / "input");
    fs::create_directories(d / "templates");
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(ProcessRoot(), ec);
    });
    return d;
  }();
  return root;
}

// A relative path of plain names only (at most 6 parts of 64 characters).
bool SafeRelative(const std::string& path) {
  if (path.empty() || path.size() > 256 || path.front() == '/') return false;
  int parts = 0;
  for (const auto& part : fs::path(path)) {
    const std::string p = part.string();
    if (p == ".." || p == "." || p.size() > 64 || p.find('\0') != std::string::npos) return false;
    ++parts;
  }
  return parts > 0 && parts <= 6;
}

void WriteEntry(const std::string& dir, const std::string& name, const std::string& contents) {
  if (!SafeRelative(name)) return;
  std::error_code ec;
  const fs::path path = fs::path(dir) / name;
  if (name.back() == '/') {
    fs::create_directories(path, ec);
    return;
  }
  fs::create_directories(path.parent_path(), ec);
  if (fs::is_directory(path, ec)) return;
  std::ofstream(path, std::ios::binary) << contents;
}

}  // namespace

std::string FreshDir() {
  const std::string dir = (ProcessRoot() / "input").string();
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) fs::remove_all(entry.path(), ec);
  return dir;
}

std::string TemplateDir() { return (ProcessRoot() / "templates").string(); }

void WriteBytes(const std::string& path, const std::uint8_t* data, std::size_t size) {
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

void UnpackArchive(const std::uint8_t* data, std::size_t size, const std::string& dir) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string marker = "@@ ";
  std::size_t pos = text.rfind(marker, 0) == 0 ? 0 : text.find("\n" + marker);
  if (pos != 0 && pos != std::string::npos) ++pos;
  int entries = 0;
  while (pos != std::string::npos && entries < 64) {
    const std::size_t name_begin = pos + marker.size();
    const std::size_t name_end = text.find('\n', name_begin);
    const std::string name =
        text.substr(name_begin, name_end == std::string::npos ? std::string::npos : name_end - name_begin);
    const std::size_t body = name_end == std::string::npos ? text.size() : name_end + 1;
    const std::size_t next = text.find("\n" + marker, body == 0 ? 0 : body - 1);
    const std::size_t body_end = next == std::string::npos ? text.size() : next;
    WriteEntry(dir, name, body_end > body ? text.substr(body, body_end - body) : "");
    pos = next == std::string::npos ? next : next + 1;
    ++entries;
  }
}

}  // namespace o4a::fuzz
