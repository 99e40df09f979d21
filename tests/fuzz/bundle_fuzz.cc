// A model bundle's bundle.yaml (ReadBundleInfo) and the config it carries, as the subcommands that
// take --bundle read them. The input is an archive (fuzz_support.h): bundle.yaml and module files.
#include <cstdint>

#include "config_checks.h"
#include "fuzz_support.h"
#include "o4a/learn/bundle.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const o4a::Config defaults = o4a::Config::Load(o4a::fuzz::SourceDir() + "/configs/demo.yaml");
  const std::string dir = o4a::fuzz::FreshDir();
  o4a::fuzz::UnpackArchive(data, size, dir);
  o4a::fuzz::ExpectOnlyO4aErrors([&] {
    const auto info = o4a::learn::ReadBundleInfo(dir);
    o4a::fuzz::UseConfig(o4a::Config::FromString(info.config_yaml, dir + "/bundle.yaml"), defaults);
  });
  return 0;
}
