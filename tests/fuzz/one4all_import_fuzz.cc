// The one4all import (ImportOne4AllDirectory: traj_<k>/images/<t>.png + meta/<t>.json), and the
// dataset it writes, which must then read back. The input is an archive (fuzz_support.h) of the
// folder to import.
#include <cstdint>

#include "fuzz_support.h"
#include "h5_input.h"
#include "o4a/core/dataset.h"
#include "o4a/core/one4all_import.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string dir = o4a::fuzz::FreshDir();
  o4a::fuzz::UnpackArchive(data, size, dir + "/in");
  const std::string out = dir + "/imported.h5";
  bool imported = false;
  o4a::fuzz::ExpectOnlyO4aErrors([&] {
    o4a::ImportOne4AllDirectory(dir + "/in", out, nullptr);
    imported = true;
  });
  if (imported) {  // no InputError allowed here: o4a wrote this file itself
    const auto reader = o4a::DatasetReader::Open(out);
    for (int env = 0; env < static_cast<int>(reader.environments().size()); ++env) {
      reader.Actions(env);
      reader.GroundTruthPoses(env);
      reader.ReadImage(env, reader.NumFrames(env) - 1, false);
    }
  }
  o4a::fuzz::CheckNothingLeftOpen();
  return 0;
}
