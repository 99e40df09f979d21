#include "o4a/learn/bundle.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "o4a/core/atomic_write.h"
#include "o4a/core/errors.h"
#include "o4a/core/file_hash.h"
#include "o4a/core/text_file.h"

namespace o4a::learn {

namespace fs = std::filesystem;

std::string BackbonePath(const std::string& dir) { return (fs::path(dir) / "backbone.pt").string(); }
std::string InverseKinematicsPath(const std::string& dir) { return (fs::path(dir) / "ik.pt").string(); }
std::string ForwardKinematicsPath(const std::string& dir) { return (fs::path(dir) / "fk.pt").string(); }
std::string GeodesicPath(const std::string& dir, const std::string& env) {
  return (fs::path(dir) / "geodesic" / (env + ".pt")).string();
}

namespace {

// The module files a bundle lists, relative to its folder.
std::vector<std::string> ModuleFiles(const BundleInfo& info) {
  std::vector<std::string> files;
  if (info.has_local) files.insert(files.end(), {"backbone.pt", "ik.pt"});
  if (info.has_fk) files.push_back("fk.pt");
  for (const auto& env : info.geodesic_envs) files.push_back("geodesic/" + env + ".pt");
  return files;
}

}  // namespace

void WriteBundleInfo(const std::string& dir, const BundleInfo& info) {
  fs::create_directories(dir);
  YAML::Emitter y;
  y << YAML::BeginMap;
  y << YAML::Key << "format" << YAML::Value << kBundleFormat;
  y << YAML::Key << "format_version" << YAML::Value << kBundleFormatVersion;
  y << YAML::Key << "model" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "encoder" << YAML::Value << Name(info.model.encoder);
  y << YAML::Key << "image_width" << YAML::Value << info.model.image_width;
  y << YAML::Key << "image_height" << YAML::Value << info.model.image_height;
  y << YAML::Key << "embedding_dim" << YAML::Value << info.model.embedding_dim;
  y << YAML::Key << "feature_dim" << YAML::Value << info.model.feature_dim;
  y << YAML::Key << "encoder_width" << YAML::Value << info.model.encoder_width;
  y << YAML::Key << "ik_hidden" << YAML::Value << info.model.ik_hidden;
  y << YAML::Key << "fk_hidden" << YAML::Value << info.model.fk_hidden;
  y << YAML::Key << "geo_hidden" << YAML::Value << info.model.geo_hidden;
  y << YAML::Key << "geo_code_dim" << YAML::Value << info.model.geo_code_dim;
  y << YAML::EndMap;
  y << YAML::Key << "environments" << YAML::Value << YAML::Flow << info.environments;
  y << YAML::Key << "modules" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "local" << YAML::Value << info.has_local;
  y << YAML::Key << "ik_refined" << YAML::Value << info.ik_refined;
  y << YAML::Key << "fk" << YAML::Value << info.has_fk;
  y << YAML::Key << "geodesic" << YAML::Value << YAML::Flow << info.geodesic_envs;
  y << YAML::EndMap;
  if (info.step_distance > 0) y << YAML::Key << "step_distance" << YAML::Value << info.step_distance;
  // The manifest: each module file's SHA-256 (`sha256sum FILE` prints the same), checked on reading.
  y << YAML::Key << "files" << YAML::Value << YAML::BeginMap;
  for (const std::string& f : ModuleFiles(info))
    if (fs::exists(fs::path(dir) / f))
      y << YAML::Key << f << YAML::Value << Sha256OfFile((fs::path(dir) / f).string());
  y << YAML::EndMap;
  y << YAML::Key << "config" << YAML::Value << YAML::Literal << info.config_yaml;
  y << YAML::EndMap;
  const fs::path path = fs::path(dir) / "bundle.yaml";
  WriteFileAtomically(path.string(), std::string(y.c_str()) + "\n");
}

BundleInfo ReadBundleInfo(const std::string& dir, BundleCheck check) {
  const std::string path = (fs::path(dir) / "bundle.yaml").string();
  if (!fs::exists(path)) throw InputError(path, "", "not a model bundle (bundle.yaml missing)");
  const std::string text = ReadTextFile(path, "bundle.yaml");
  YAML::Node y;
  try {
    y = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(path, "", std::string("malformed YAML: ") + e.what());
  }
  auto need = [&](const YAML::Node& n, const std::string& key) {
    if (!n[key]) throw InputError(path, key, "missing");
    return n[key];
  };
  BundleInfo info;
  std::vector<std::pair<std::string, std::string>> manifest;  // file, SHA-256
  try {
    if (need(y, "format").as<std::string>() != kBundleFormat)
      throw InputError(path, "format", "not an o4a bundle");
    const int version = need(y, "format_version").as<int>();
    if (version != kBundleFormatVersion)
      throw InputError(path, "format_version", "unsupported version " + std::to_string(version));
    const YAML::Node m = need(y, "model");
    info.model.encoder = ParseEncoder(need(m, "encoder").as<std::string>(), path);
    info.model.image_width = need(m, "image_width").as<int>();
    info.model.image_height = need(m, "image_height").as<int>();
    info.model.embedding_dim = need(m, "embedding_dim").as<int>();
    info.model.feature_dim = need(m, "feature_dim").as<int>();
    info.model.encoder_width = need(m, "encoder_width").as<int>();
    info.model.ik_hidden = need(m, "ik_hidden").as<int>();
    info.model.fk_hidden = need(m, "fk_hidden").as<int>();
    info.model.geo_hidden = need(m, "geo_hidden").as<int>();
    info.model.geo_code_dim = need(m, "geo_code_dim").as<int>();
    info.environments = need(y, "environments").as<std::vector<std::string>>();
    const YAML::Node mod = need(y, "modules");
    info.has_local = need(mod, "local").as<bool>();
    info.has_fk = need(mod, "fk").as<bool>();
    info.ik_refined = mod["ik_refined"] ? mod["ik_refined"].as<bool>() : false;  // absent in older bundles
    info.geodesic_envs = need(mod, "geodesic").as<std::vector<std::string>>();
    info.step_distance = y["step_distance"] ? y["step_distance"].as<double>() : 0.0;
    if (!(info.step_distance >= 0) || !std::isfinite(info.step_distance))
      throw InputError(path, "step_distance", "must be a finite distance >= 0");
    info.config_yaml = y["config"] ? y["config"].as<std::string>() : "";
    if (y["files"])  // absent in older bundles
      for (const auto& kv : y["files"])
        manifest.emplace_back(kv.first.as<std::string>(), kv.second.as<std::string>());
  } catch (const YAML::Exception& e) {
    throw InputError(path, "", std::string("wrong type in bundle.yaml: ") + e.what());
  }
  std::string why;
  if (!info.model.IsValid(&why)) throw InputError(path, "model", why);
  auto must_exist = [&](const std::string& file) {
    if (!fs::exists(file)) throw InputError(path, "modules", "listed module file is missing: " + file);
  };
  if (info.has_local) {
    must_exist(BackbonePath(dir));
    must_exist(InverseKinematicsPath(dir));
  }
  if (info.has_fk) must_exist(ForwardKinematicsPath(dir));
  for (const auto& env : info.geodesic_envs) must_exist(GeodesicPath(dir, env));
  if (check == BundleCheck::kVerifyFiles)
    for (const auto& [file, sha256] : manifest) {
      const std::string module = (fs::path(dir) / file).string();
      if (!fs::exists(module)) throw InputError(path, "files", "the manifest's " + file + " is missing");
      if (Sha256OfFile(module) != sha256)
        throw InputError(
            module, "SHA-256",
            "differs from bundle.yaml's manifest: the file is corrupt or was replaced (retrain the stage "
            "that writes it, or restore it)");
    }
  return info;
}

}  // namespace o4a::learn
