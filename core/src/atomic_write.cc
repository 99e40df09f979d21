#include "o4a/core/atomic_write.h"

#include <cstdio>
#include <fstream>

#include "o4a/core/errors.h"
#include "o4a/core/temp_files.h"

namespace o4a {

void WriteFileAtomically(const std::string& path, const std::string& bytes) {
  const std::string partial = path + ".partial";
  TempFileGuard guard(partial);
  {
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    if (!out) throw IoError(path, "", "cannot open " + partial + " for writing");
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) {
      std::remove(partial.c_str());
      throw IoError(path, "", "write failed (disk full?)");
    }
  }
  if (std::rename(partial.c_str(), path.c_str()) != 0) {
    std::remove(partial.c_str());
    throw IoError(path, "", "cannot move the finished file into place");
  }
}

}  // namespace o4a
