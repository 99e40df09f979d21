#include "o4a/core/dataset.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "o4a/core/errors.h"

namespace o4a {

namespace {
constexpr std::int64_t kImageChunkRows = 32;
}

struct DatasetWriter::Open {
  EnvironmentInfo info;
  H5File::Appender front, back, action, pose;
  std::vector<std::int64_t> traj_begin, traj_length;
};

DatasetWriter::DatasetWriter(const std::string& path, const std::string& config_yaml, int deflate_level)
    : path_(path),
      partial_path_(path + ".partial"),
      partial_guard_(partial_path_),
      deflate_level_(deflate_level),
      file_(H5File::Create(path + ".partial")) {
  file_.WriteAttribute("/", "format", std::string(kDatasetFormat));
  file_.WriteAttribute("/", "format_version", kDatasetFormatVersion);
  file_.WriteAttribute("/", "config", config_yaml);
  file_.CreateGroup("/envs");
}

DatasetWriter::~DatasetWriter() {
  if (!finished_) {
    open_.reset();
    try {
      file_.Close();
    } catch (...) {
    }
    std::error_code ec;
    std::filesystem::remove(partial_path_, ec);
  }
}

void DatasetWriter::BeginEnvironment(const EnvironmentInfo& info) {
  O4A_CHECK(!open_, "EndEnvironment() must close the previous environment");
  O4A_CHECK(info.image_width > 0 && info.image_height > 0, "image size must be positive");
  for (const auto& n : env_names_)
    if (n == info.name) throw InputError(path_, info.name, "duplicate environment name");
  const std::string g = "/envs/" + info.name;
  file_.CreateGroup(g);
  file_.CreateGroup(g + "/gt");
  const std::vector<std::int64_t> image_row{info.image_height, info.image_width, 3};
  open_.reset(
      new Open{info,
               file_.CreateAppender<std::uint8_t>(g + "/front", image_row, kImageChunkRows, deflate_level_),
               file_.CreateAppender<std::uint8_t>(g + "/back", image_row, kImageChunkRows, deflate_level_),
               file_.CreateAppender<std::int8_t>(g + "/action", {}, 4096, 0),
               file_.CreateAppender<double>(g + "/gt/pose", {3}, 4096, 0),
               {},
               {}});
  env_names_.push_back(info.name);
}

void DatasetWriter::Append(const TrajectoryRecord& t) {
  O4A_CHECK(open_ != nullptr, "BeginEnvironment() first");
  const size_t n = t.front.size();
  O4A_CHECK(t.back.size() == n && t.actions.size() == n && t.poses.size() == n,
            "trajectory arrays must have equal lengths");
  if (n == 0) return;
  const auto& info = open_->info;
  const size_t frame_bytes = static_cast<size_t>(info.image_width) * info.image_height * 3;
  std::vector<std::uint8_t> front(n * frame_bytes), back(n * frame_bytes);
  std::vector<double> poses(n * 3);
  for (size_t i = 0; i < n; ++i) {
    O4A_CHECK(t.front[i].width == info.image_width && t.front[i].height == info.image_height &&
                  t.back[i].width == info.image_width && t.back[i].height == info.image_height,
              "image size differs from the environment's");
    std::copy(t.front[i].rgb.begin(), t.front[i].rgb.end(), front.begin() + i * frame_bytes);
    std::copy(t.back[i].rgb.begin(), t.back[i].rgb.end(), back.begin() + i * frame_bytes);
    poses[3 * i] = t.poses[i].x;
    poses[3 * i + 1] = t.poses[i].y;
    poses[3 * i + 2] = t.poses[i].theta;
  }
  open_->traj_begin.push_back(open_->front.rows());
  open_->traj_length.push_back(static_cast<std::int64_t>(n));
  open_->front.Append(front.data(), static_cast<std::int64_t>(n));
  open_->back.Append(back.data(), static_cast<std::int64_t>(n));
  open_->action.Append(t.actions.data(), static_cast<std::int64_t>(n));
  open_->pose.Append(poses.data(), static_cast<std::int64_t>(n));
}

void DatasetWriter::EndEnvironment() {
  O4A_CHECK(open_ != nullptr, "BeginEnvironment() first");
  const auto& info = open_->info;
  const std::string g = "/envs/" + info.name;
  const std::int64_t k = static_cast<std::int64_t>(open_->traj_begin.size());
  file_.Write<std::int64_t>(g + "/traj_start", {k}, open_->traj_begin);
  file_.Write<std::int64_t>(g + "/traj_length", {k}, open_->traj_length);
  file_.WriteAttribute(g, "map", info.map_spec);
  file_.WriteAttribute(g, "map_yaml", info.map_yaml);
  file_.WriteAttribute(g, "image_width", static_cast<std::int64_t>(info.image_width));
  file_.WriteAttribute(g, "image_height", static_cast<std::int64_t>(info.image_height));
  file_.WriteAttribute(g, "hfov_deg", info.hfov_deg);
  file_.WriteAttribute(g, "forward_step_m", info.forward_step_m);
  file_.WriteAttribute(g, "rotate_step_deg", info.rotate_step_deg);
  file_.WriteAttribute(g, "agent_radius_m", info.agent_radius_m);
  file_.WriteAttribute(g, "seed", info.seed);
  open_.reset();
}

void DatasetWriter::Finish() {
  O4A_CHECK(!open_, "EndEnvironment() before Finish()");
  std::string names;
  for (size_t i = 0; i < env_names_.size(); ++i) names += (i ? "," : "") + env_names_[i];
  file_.WriteAttribute("/", "environments", names);
  file_.Close();
  std::error_code ec;
  std::filesystem::rename(partial_path_, path_, ec);
  if (ec) throw IoError(path_, "", "cannot move finished dataset into place: " + ec.message());
  partial_guard_.Release();
  finished_ = true;
}

// ---------------------------------------------------------------------------------------

namespace {

// A view's width or height: an int of the in-memory Image, and no camera has 2^16 pixels a side.
int ImageSide(const H5File& f, const std::string& group, const std::string& name) {
  const std::int64_t v = f.ReadIntAttribute(group, name);
  if (v < 1 || v > 65535) throw InputError(f.path(), group + "@" + name, "must lie in [1, 65535]");
  return static_cast<int>(v);
}

// A camera or motion parameter: finite and > 0 (NaN would pass silently into an audit's simulator).
double Positive(const H5File& f, const std::string& group, const std::string& name) {
  const double v = f.ReadDoubleAttribute(group, name);
  if (!(v > 0) || !std::isfinite(v)) throw InputError(f.path(), group + "@" + name, "must be finite and > 0");
  return v;
}

}  // namespace

DatasetReader DatasetReader::Open(const std::string& path) {
  DatasetReader r(H5File::OpenRead(path));
  H5File& f = r.file_;
  if (!f.HasAttribute("/", "format") || f.ReadStringAttribute("/", "format") != kDatasetFormat)
    throw InputError(path, "/@format",
                     std::string("not an o4a dataset (expected format '") + kDatasetFormat + "')");
  const std::int64_t version = f.ReadIntAttribute("/", "format_version");
  if (version != kDatasetFormatVersion)
    throw InputError(path, "/@format_version",
                     "unsupported version " + std::to_string(version) + " (this build reads " +
                         std::to_string(kDatasetFormatVersion) + ")");
  r.config_yaml_ = f.HasAttribute("/", "config") ? f.ReadStringAttribute("/", "config") : "";
  // Environment order is the file's order, recorded explicitly (HDF5 lists by name).
  std::vector<std::string> names;
  if (f.HasAttribute("/", "environments")) {
    const std::string list = f.ReadStringAttribute("/", "environments");
    size_t pos = 0;
    while (pos <= list.size() && !list.empty()) {
      const size_t comma = list.find(',', pos);
      names.push_back(list.substr(pos, comma - pos));
      if (comma == std::string::npos) break;
      pos = comma + 1;
    }
  } else {
    names = f.ListGroup("/envs");
  }
  if (names.empty()) throw InputError(path, "/envs", "the dataset has no environments");
  for (const auto& name : names) {
    const std::string g = "/envs/" + name;
    if (!f.Exists(g)) throw InputError(path, g, "environment listed but missing");
    EnvironmentInfo info;
    info.name = name;
    info.map_spec = f.ReadStringAttribute(g, "map");
    info.map_yaml = f.HasAttribute(g, "map_yaml") ? f.ReadStringAttribute(g, "map_yaml") : "";
    info.image_width = ImageSide(f, g, "image_width");
    info.image_height = ImageSide(f, g, "image_height");
    info.hfov_deg = Positive(f, g, "hfov_deg");
    info.forward_step_m = Positive(f, g, "forward_step_m");
    info.rotate_step_deg = Positive(f, g, "rotate_step_deg");
    info.agent_radius_m = Positive(f, g, "agent_radius_m");
    info.seed = f.ReadIntAttribute(g, "seed");
    const auto front = f.Shape(g + "/front");
    const auto back = f.Shape(g + "/back");
    const std::vector<std::int64_t> want{info.image_height, info.image_width, 3};
    if (front.size() != 4 || std::vector<std::int64_t>(front.begin() + 1, front.end()) != want)
      throw InputError(
          path, g + "/front",
          "expected shape [N," + std::to_string(want[0]) + "," + std::to_string(want[1]) + ",3]");
    if (back != front) throw InputError(path, g + "/back", "shape differs from front");
    const std::int64_t n = front[0];
    if (f.Shape(g + "/action") != std::vector<std::int64_t>{n})
      throw InputError(path, g + "/action", "expected shape [" + std::to_string(n) + "]");
    if (f.Shape(g + "/gt/pose") != std::vector<std::int64_t>{n, 3})
      throw InputError(path, g + "/gt/pose", "expected shape [" + std::to_string(n) + ",3]");
    const auto starts = f.Shape(g + "/traj_start");
    if (starts.size() != 1 || f.Shape(g + "/traj_length") != starts)
      throw InputError(path, g + "/traj_length", "must match traj_start");
    r.envs_.push_back(info);
    r.frames_.push_back(n);
    // Trajectories must tile [0, n) in order.
    std::int64_t expect = 0;
    for (const auto& span : r.Trajectories(static_cast<int>(r.envs_.size()) - 1)) {
      if (span.begin != expect || span.length <= 0 || span.length > n - expect)
        throw InputError(path, g + "/traj_start", "trajectories must tile the frames in order");
      expect += span.length;
    }
    if (expect != n) throw InputError(path, g + "/traj_length", "lengths do not sum to N");
  }
  return r;
}

int DatasetReader::FindEnvironment(const std::string& name) const {
  for (size_t i = 0; i < envs_.size(); ++i)
    if (envs_[i].name == name) return static_cast<int>(i);
  return -1;
}

std::int64_t DatasetReader::TotalFrames() const {
  std::int64_t total = 0;
  for (auto n : frames_) total += n;
  return total;
}

std::int64_t DatasetReader::GlobalOffset(int env) const {
  std::int64_t offset = 0;
  for (int i = 0; i < env; ++i) offset += frames_[i];
  return offset;
}

std::vector<TrajectorySpan> DatasetReader::Trajectories(int env) const {
  const auto starts = file_.Read<std::int64_t>(Group(env) + "/traj_start", nullptr);
  const auto lengths = file_.Read<std::int64_t>(Group(env) + "/traj_length", nullptr);
  std::vector<TrajectorySpan> spans(starts.size());
  for (size_t i = 0; i < spans.size(); ++i) spans[i] = {starts[i], lengths[i]};
  return spans;
}

std::vector<std::int8_t> DatasetReader::Actions(int env) const {
  auto actions = file_.Read<std::int8_t>(Group(env) + "/action", nullptr);
  for (auto a : actions)
    if (a != kNoAction && !ActionFromId(a))
      throw InputError(path(), Group(env) + "/action", "unknown action id " + std::to_string(a));
  return actions;
}

void DatasetReader::ReadFrames(int env, std::int64_t begin, std::int64_t count, std::uint8_t* front,
                               std::uint8_t* back) const {
  if (front) file_.ReadRows<std::uint8_t>(Group(env) + "/front", begin, count, front);
  if (back) file_.ReadRows<std::uint8_t>(Group(env) + "/back", begin, count, back);
}

Image DatasetReader::ReadImage(int env, std::int64_t frame, bool back_camera) const {
  Image img(envs_[env].image_width, envs_[env].image_height);
  file_.ReadRows<std::uint8_t>(Group(env) + (back_camera ? "/back" : "/front"), frame, 1, img.rgb.data());
  return img;
}

std::vector<Pose2> DatasetReader::GroundTruthPoses(int env) const {
  const auto flat = file_.Read<double>(Group(env) + "/gt/pose", nullptr);
  std::vector<Pose2> poses(flat.size() / 3);
  for (size_t i = 0; i < poses.size(); ++i) {
    poses[i] = {flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]};
    if (!std::isfinite(poses[i].x) || !std::isfinite(poses[i].y) || !std::isfinite(poses[i].theta))
      throw InputError(path(), Group(env) + "/gt/pose", "non-finite pose at frame " + std::to_string(i));
  }
  return poses;
}

}  // namespace o4a
