// map_server maps (LoadMapServerYaml: the YAML and its PGM/PNG/BMP image), then the navigable space
// every map goes through. The input is an archive (fuzz_support.h): map.yaml and image files.
#include <cstdint>

#include "fuzz_support.h"
#include "o4a/sim/map_loader.h"
#include "o4a/sim/occupancy_map.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string dir = o4a::fuzz::FreshDir();
  o4a::fuzz::UnpackArchive(data, size, dir);
  o4a::fuzz::ExpectOnlyO4aErrors([&] {
    const auto map = o4a::sim::LoadMapServerYaml(dir + "/map.yaml");
    o4a::sim::NavigableReport report;
    o4a::sim::ComputeNavigableSpace(map, 0.18, map.name(), &report);
  });
  return 0;
}
