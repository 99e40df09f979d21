// Point tables (ReadPointTable): the first byte picks CSV, .npy or an HDF5 dataset (h5_input.h).
#include <cstdint>

#include "fuzz_support.h"
#include "h5_input.h"
#include "o4a/core/point_table.h"
#include "valid_files.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const o4a::fuzz::H5Vocabulary vocab{{"/pts", "/grp/pts"}, {}, {"/pts", "/grp"}};
  static const std::string valid = [] {
    const std::string path = o4a::fuzz::TemplateDir() + "/valid.h5";
    o4a::fuzz::WriteValidPointsH5(path);
    return path;
  }();
  if (size == 0) return 0;
  const std::string dir = o4a::fuzz::FreshDir();
  std::string spec;
  switch (data[0] % 3) {
    case 0:
      spec = dir + "/points.csv";
      o4a::fuzz::WriteBytes(spec, data + 1, size - 1);
      break;
    case 1:
      spec = dir + "/points.npy";
      o4a::fuzz::WriteBytes(spec, data + 1, size - 1);
      break;
    default:
      o4a::fuzz::BuildH5Input(data + 1, size - 1, valid, vocab, dir + "/points.h5");
      spec = dir + "/points.h5:/pts";
  }
  o4a::fuzz::ExpectOnlyO4aErrors([&] { o4a::ReadPointTable(spec); });
  o4a::fuzz::CheckNothingLeftOpen();
  return 0;
}
