#pragma once
// What every fuzz target shares: a scratch folder for the files a reader takes by path, a small
// archive format for inputs that are several files, and the rule that o4a's own error types are
// the expected outcome of bad input (anything else escapes and libFuzzer reports it).
#include <cstddef>
#include <cstdint>
#include <string>

#include "o4a/core/errors.h"

namespace o4a::fuzz {

// An empty folder of this process (under $TMPDIR, else /dev/shm or /tmp), emptied on every call.
std::string FreshDir();
// A folder of this process that FreshDir leaves alone, for the well-formed files edits start from.
std::string TemplateDir();

// Writes `size` bytes to `path`.
void WriteBytes(const std::string& path, const std::uint8_t* data, std::size_t size);

// Unpacks an archive into `dir`: entries start with a line "@@ relative/path", the bytes up to the
// next such line (or the end) are that file's contents; a path ending in '/' is a folder. Paths
// that would leave `dir` (absolute, "..") are skipped, so the fuzzer writes only under `dir`.
void UnpackArchive(const std::uint8_t* data, std::size_t size, const std::string& dir);

// Runs a reader; its documented errors are the expected answer to bad input.
template <typename Read>
void ExpectOnlyO4aErrors(const Read& read) {
  try {
    read();
  } catch (const InputError&) {
  } catch (const IoError&) {
  } catch (const NumericalError&) {
  }
}

// The source tree (configs/, maps/), compiled in.
inline std::string SourceDir() { return O4A_SOURCE_DIR; }

}  // namespace o4a::fuzz
