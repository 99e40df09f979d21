// Configs (Config::Load with demo.yaml as the reference, `base:` chains, --set overrides), and every
// options struct read from them. The input is an archive (fuzz_support.h): config.yaml, the files its
// `base:` may name, and `set`, one override a line.
#include <cstdint>
#include <fstream>

#include "config_checks.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const o4a::Config defaults = o4a::Config::Load(o4a::fuzz::SourceDir() + "/configs/demo.yaml");
  const std::string dir = o4a::fuzz::FreshDir();
  o4a::fuzz::UnpackArchive(data, size, dir);
  o4a::fuzz::ExpectOnlyO4aErrors([&] {
    o4a::Config c = o4a::Config::Load(dir + "/config.yaml", defaults);
    std::ifstream overrides(dir + "/set");
    for (std::string line; std::getline(overrides, line);) c.Set(line);
    o4a::fuzz::UseConfig(c, defaults);
  });
  return 0;
}
