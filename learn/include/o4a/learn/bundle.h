#pragma once
// The model bundle: a folder with bundle.yaml (format, version, model options, the
// environments, which modules are present, the config that produced it) and one file
// per module: backbone.pt, ik.pt, fk.pt, geodesic/<env>.pt.
#include <string>
#include <vector>

#include "o4a/learn/options.h"

namespace o4a::learn {

constexpr const char* kBundleFormat = "o4a.bundle";
constexpr int kBundleFormatVersion = 1;

struct BundleInfo {
  ModelOptions model;
  std::vector<std::string> environments;  // in dataset order
  bool has_local = false;                 // backbone + ik
  bool ik_refined = false;                // f† refined on cached embeddings (train ik)
  bool has_fk = false;
  std::vector<std::string> geodesic_envs;
  // Median d_h between consecutive training frames: one action in latent units (Eq. 2 aims
  // at m+; an h trained briefly sits above it). 0 when not measured (older bundles).
  double step_distance = 0.0;
  std::string config_yaml;
};

// Writes bundle.yaml atomically, with a manifest of the module files' SHA-256 (write the
// modules first).
void WriteBundleInfo(const std::string& dir, const BundleInfo& info);

// kTrustFiles is for the trainers, which rewrite a module and then bundle.yaml: a crash in
// between must not lock the user out of rerunning the stage. Everything that uses the models
// verifies them.
enum class BundleCheck { kVerifyFiles, kTrustFiles };
// Reads and validates bundle.yaml, that every listed module file exists and (kVerifyFiles)
// that each matches its SHA-256 in the manifest (older bundles have none).
BundleInfo ReadBundleInfo(const std::string& dir, BundleCheck check = BundleCheck::kVerifyFiles);

std::string BackbonePath(const std::string& dir);
std::string InverseKinematicsPath(const std::string& dir);
std::string ForwardKinematicsPath(const std::string& dir);
std::string GeodesicPath(const std::string& dir, const std::string& env);

}  // namespace o4a::learn
