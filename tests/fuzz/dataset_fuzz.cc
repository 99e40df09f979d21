// dataset.h5 (DatasetReader): open, then everything the pipeline reads from it.
#include <cstdint>

#include "fuzz_support.h"
#include "h5_input.h"
#include "o4a/core/dataset.h"
#include "valid_files.h"

namespace {

o4a::fuzz::H5Vocabulary Vocabulary() {
  o4a::fuzz::H5Vocabulary v;
  v.attributes = {{"/", "format"}, {"/", "format_version"}, {"/", "config"}, {"/", "environments"}};
  for (const std::string env : {"/envs/a", "/envs/b", "/envs/c"}) {
    for (const char* d : {"/front", "/back", "/action", "/gt/pose", "/traj_start", "/traj_length"})
      v.datasets.push_back(env + d);
    for (const char* a : {"map", "map_yaml", "image_width", "image_height", "hfov_deg", "forward_step_m",
                          "rotate_step_deg", "agent_radius_m", "seed"})
      v.attributes.push_back({env, a});
  }
  v.groups = {"/envs/c", "/envs/a/front", "/envs/b/gt/pose", "/envs/a/gt"};
  return v;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const o4a::fuzz::H5Vocabulary vocab = Vocabulary();
  static const std::string valid = [] {
    const std::string path = o4a::fuzz::TemplateDir() + "/valid.h5";
    o4a::fuzz::WriteValidDataset(path);
    return path;
  }();
  const std::string path = o4a::fuzz::FreshDir() + "/data.h5";
  o4a::fuzz::BuildH5Input(data, size, valid, vocab, path);
  o4a::fuzz::ExpectOnlyO4aErrors([&] {
    const auto reader = o4a::DatasetReader::Open(path);
    for (int env = 0; env < static_cast<int>(reader.environments().size()); ++env) {
      const std::int64_t n = reader.NumFrames(env);
      reader.Trajectories(env);
      reader.Actions(env);
      reader.GroundTruthPoses(env);
      const auto& info = reader.environments()[env];
      if (n == 0) continue;
      reader.ReadImage(env, n - 1, true);
      // All frames at once where the buffer is small (the pipeline reads them in batches).
      const double bytes = 3.0 * info.image_width * info.image_height * static_cast<double>(n);
      if (bytes <= (1 << 24)) {
        std::vector<std::uint8_t> front(static_cast<std::size_t>(bytes)), back(front.size());
        reader.ReadFrames(env, 0, n, front.data(), back.data());
      }
    }
  });
  o4a::fuzz::CheckNothingLeftOpen();
  return 0;
}
