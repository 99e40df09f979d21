#include "o4a/core/one4all_import.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <regex>

#include "o4a/core/dataset.h"
#include "o4a/core/errors.h"
#include "o4a/core/text_file.h"

namespace o4a {

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> NumberedEntries(const fs::path& dir, const std::regex& pattern, bool dirs) {
  std::vector<std::pair<long, fs::path>> found;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    std::smatch m;
    const std::string name = e.path().filename().string();
    if ((dirs ? e.is_directory() : e.is_regular_file()) && std::regex_match(name, m, pattern)) {
      const std::string digits = m[1].str();
      long number = 0;
      const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), number);
      if (error != std::errc() || end != digits.data() + digits.size())
        throw InputError(e.path().string(), "", "the number in the name is too large");
      found.push_back({number, e.path()});
    }
  }
  std::sort(found.begin(), found.end());
  std::vector<fs::path> out;
  for (auto& f : found) out.push_back(f.second);
  return out;
}

bool HasTrajectories(const fs::path& dir) {
  return !NumberedEntries(dir, std::regex("traj_(\\d+)"), true).empty();
}

double NumberField(const nlohmann::json& obj, const std::string& key, const std::string& file) {
  if (!obj.contains(key) || !obj[key].is_number())
    throw InputError(file, "pose." + key, "missing or not a number");
  return obj[key].get<double>();
}

Pose2 ReadPose(const nlohmann::json& meta, const std::string& file) {
  if (!meta.contains("pose") || !meta["pose"].is_object()) throw InputError(file, "pose", "missing");
  const auto& p = meta["pose"];
  const double qw = NumberField(p, "orientation.w", file), qx = NumberField(p, "orientation.x", file);
  const double qy = NumberField(p, "orientation.y", file), qz = NumberField(p, "orientation.z", file);
  // Heading: yaw about z, as the authors' loader takes it (their x, y are the ground plane).
  const double yaw = std::atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz));
  return {NumberField(p, "x", file), NumberField(p, "y", file), yaw};
}

std::int8_t ReadAction(const nlohmann::json& meta, const std::string& file) {
  if (!meta.contains("actions")) throw InputError(file, "actions", "missing");
  nlohmann::json a = meta["actions"];
  if (a.is_object() && !a.empty()) a = a.begin().value();
  if (a.is_array() && !a.empty()) a = a[0];
  if (!a.is_number_integer()) throw InputError(file, "actions", "expected a Habitat action id");
  const int id = a.get<int>();
  if (!ActionFromId(id)) throw InputError(file, "actions", "unknown Habitat action id " + std::to_string(id));
  return static_cast<std::int8_t>(id);
}

}  // namespace

std::string ImportSummary::BriefReport() const {
  return std::to_string(environments) + " environment(s), " + std::to_string(trajectories) +
         " trajectories, " + std::to_string(frames) + " frames";
}

ImportSummary ImportOne4AllDirectory(const std::string& dir, const std::string& out_path,
                                     const ProgressCallback& progress) {
  const fs::path root(dir);
  if (!fs::is_directory(root)) throw InputError(dir, "", "not a directory");
  std::vector<std::pair<std::string, fs::path>> envs;
  if (HasTrajectories(root)) {
    envs.push_back(
        {root.filename().empty() ? root.parent_path().filename().string() : root.filename().string(), root});
  } else {
    std::vector<fs::path> subdirs;
    for (const auto& e : fs::directory_iterator(root))
      if (e.is_directory() && HasTrajectories(e.path())) subdirs.push_back(e.path());
    std::sort(subdirs.begin(), subdirs.end());
    for (const auto& s : subdirs) envs.push_back({s.filename().string(), s});
  }
  if (envs.empty())
    throw InputError(dir, "", "no traj_<k>/ folders found (expected DIR/traj_k or DIR/<env>/traj_k)");

  std::int64_t total = 0;
  for (const auto& [name, path] : envs)
    for (const auto& t : NumberedEntries(path, std::regex("traj_(\\d+)"), true))
      total +=
          static_cast<std::int64_t>(NumberedEntries(t / "images", std::regex("(\\d+)\\.png"), false).size());

  if (total == 0) throw InputError(dir, "", "no frames: the traj_<k>/ folders hold no images/<t>.png");
  DatasetWriter writer(out_path, "imported_from: " + dir + "\n");
  ImportSummary summary;
  for (const auto& [name, path] : envs) {
    EnvironmentInfo info;
    info.name = name;
    info.map_spec = "imported:" + path.string();
    bool started = false;
    for (const auto& traj : NumberedEntries(path, std::regex("traj_(\\d+)"), true)) {
      const auto images = NumberedEntries(traj / "images", std::regex("(\\d+)\\.png"), false);
      if (images.empty()) continue;
      TrajectoryRecord rec;
      for (size_t t = 0; t < images.size(); ++t) {
        cv::Mat bgr = cv::imread(images[t].string(), cv::IMREAD_COLOR);
        if (bgr.empty()) throw InputError(images[t].string(), "", "cannot decode PNG");
        if (bgr.cols % 2 != 0)
          throw InputError(images[t].string(), "", "expected front|back side by side (even width)");
        const int w = bgr.cols / 2, h = bgr.rows;
        if (!started) {
          info.image_width = w;
          info.image_height = h;
          writer.BeginEnvironment(info);
          started = true;
        } else if (w != info.image_width || h != info.image_height) {
          throw InputError(images[t].string(), "", "image size differs from the environment's first frame");
        }
        cv::Mat rgb;
        cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
        Image front(w, h), back(w, h);
        for (int v = 0; v < h; ++v) {
          const std::uint8_t* row = rgb.ptr<std::uint8_t>(v);
          std::copy(row, row + 3 * w, front.pixel(0, v));
          std::copy(row + 3 * w, row + 6 * w, back.pixel(0, v));
        }
        const fs::path meta_path = traj / "meta" / (images[t].stem().string() + ".json");
        if (!fs::exists(meta_path))
          throw InputError(meta_path.string(), "", "missing meta file for " + images[t].string());
        // A folder named like the file is an InputError, not a std::ios_failure from the stream.
        const std::string meta_text = ReadTextFile(meta_path.string(), "meta file");
        nlohmann::json meta;
        try {
          meta = nlohmann::json::parse(meta_text);
        } catch (const nlohmann::json::exception& e) {
          throw InputError(meta_path.string(), "", std::string("malformed JSON: ") + e.what());
        }
        rec.front.push_back(std::move(front));
        rec.back.push_back(std::move(back));
        rec.poses.push_back(ReadPose(meta, meta_path.string()));
        rec.actions.push_back(t + 1 < images.size() ? ReadAction(meta, meta_path.string()) : kNoAction);
      }
      writer.Append(rec);
      summary.frames += static_cast<std::int64_t>(rec.front.size());
      ++summary.trajectories;
      if (progress) progress(summary.frames, total, "");
    }
    if (started) {
      writer.EndEnvironment();
      ++summary.environments;
    }
  }
  writer.Finish();
  return summary;
}

}  // namespace o4a
