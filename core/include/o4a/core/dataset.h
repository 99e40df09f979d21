#pragma once
// The dataset file (docs/FORMATS.md): per environment, front/back images, the
// actions, trajectory boundaries, and ground-truth poses kept apart for audits.
// The learning side reads images and actions only; GroundTruthPoses() is the one
// door to poses and is named so that its use stands out.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "o4a/core/hdf5_file.h"
#include "o4a/core/observation.h"
#include "o4a/core/pose.h"
#include "o4a/core/temp_files.h"

namespace o4a {

constexpr const char* kDatasetFormat = "o4a.dataset";
constexpr std::int64_t kDatasetFormatVersion = 1;

struct EnvironmentInfo {
  std::string name;      // group name, unique in the file
  std::string map_spec;  // how the map was named ("apartment", "random:seed=3,area=90", a path)
  std::string map_yaml;  // the map_server YAML text, for provenance (may be empty)
  int image_width = 0;
  int image_height = 0;
  double hfov_deg = 90.0;
  double forward_step_m = 0.25;
  double rotate_step_deg = 15.0;
  double agent_radius_m = 0.18;
  std::int64_t seed = 0;
};

struct TrajectorySpan {
  std::int64_t begin = 0;   // first frame, within its environment
  std::int64_t length = 0;  // frames
};

// One trajectory as it is appended: frames[t] and actions[t] (the action taken from
// frame t to t+1; kNoAction for the last frame).
struct TrajectoryRecord {
  std::vector<Image> front;
  std::vector<Image> back;
  std::vector<std::int8_t> actions;
  std::vector<Pose2> poses;  // ground truth
};

// Writes to "<path>.partial" and renames on Finish(), so a crash never leaves a file
// that looks complete.
class DatasetWriter {
 public:
  DatasetWriter(const std::string& path, const std::string& config_yaml, int deflate_level = 1);
  ~DatasetWriter();

  void BeginEnvironment(const EnvironmentInfo& info);
  void Append(const TrajectoryRecord& trajectory);
  void EndEnvironment();
  void Finish();

 private:
  struct Open;
  std::string path_;
  std::string partial_path_;
  TempFileGuard partial_guard_;  // removes the .partial on SIGINT/SIGTERM
  int deflate_level_;
  H5File file_;
  std::vector<std::string> env_names_;
  std::unique_ptr<Open> open_;
  bool finished_ = false;
};

class DatasetReader {
 public:
  // Validates the format tag, version, and every environment's shapes.
  static DatasetReader Open(const std::string& path);

  const std::string& path() const { return file_.path(); }
  const std::string& config_yaml() const { return config_yaml_; }
  const std::vector<EnvironmentInfo>& environments() const { return envs_; }
  int FindEnvironment(const std::string& name) const;  // -1 when absent
  std::int64_t NumFrames(int env) const { return frames_[env]; }
  std::int64_t TotalFrames() const;
  // Index of the first frame of `env` when frames are numbered in file order across
  // environments (the numbering graphs use).
  std::int64_t GlobalOffset(int env) const;

  std::vector<TrajectorySpan> Trajectories(int env) const;
  std::vector<std::int8_t> Actions(int env) const;
  // Reads frames [begin, begin + count) into H*W*3 bytes per frame (either pointer may be null).
  void ReadFrames(int env, std::int64_t begin, std::int64_t count, std::uint8_t* front,
                  std::uint8_t* back) const;
  Image ReadImage(int env, std::int64_t frame, bool back_camera) const;
  // Ground truth, for audits and evaluation only: never for learning.
  std::vector<Pose2> GroundTruthPoses(int env) const;

 private:
  explicit DatasetReader(H5File file) : file_(std::move(file)) {}
  std::string Group(int env) const { return "/envs/" + envs_[env].name; }
  H5File file_;
  std::string config_yaml_;
  std::vector<EnvironmentInfo> envs_;
  std::vector<std::int64_t> frames_;
};

}  // namespace o4a
