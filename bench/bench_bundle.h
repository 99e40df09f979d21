#pragma once
// A bundle with the demo model sizes, trained for one step on a tiny dataset collected on the
// fly: weights whose shapes (not quality) are what the speed benchmarks need.
#include <filesystem>
#include <memory>

#include "o4a/core/dataset.h"
#include "o4a/learn/graph_builder.h"
#include "o4a/learn/models.h"
#include "o4a/learn/torch_runtime.h"
#include "o4a/learn/train_heads.h"
#include "o4a/learn/train_local.h"
#include "o4a/sim/explorer.h"
#include "o4a/sim/map_loader.h"

namespace o4a::bench {

// A dataset of the default map at `path` (seed 1): `trajectories` runs of `steps` frames.
inline void CollectApartment(const std::string& path, const o4a::sim::SimulatorOptions& options,
                             int trajectories, int steps) {
  const o4a::sim::World world(
      o4a::sim::LoadMapServerYaml(std::string(O4A_SOURCE_DIR) + "/maps/apartment.yaml"), options,
      "apartment");
  o4a::DatasetWriter w(path, "");
  w.BeginEnvironment(o4a::sim::MakeEnvironmentInfo("apartment", "apartment", options, 1));
  o4a::sim::CollectOptions c;
  c.trajectories = trajectories;
  c.explorer.steps = steps;
  o4a::sim::CollectEnvironment(world, c, 1, &w, nullptr);
  w.EndEnvironment();
  w.Finish();
}

inline std::shared_ptr<const o4a::learn::Models> DemoSizedBundle() {
  static std::shared_ptr<const o4a::learn::Models> models = [] {
    namespace fs = std::filesystem;
    const std::string dir = (fs::temp_directory_path() / "o4a_bench_bundle").string();
    fs::remove_all(dir);
    fs::create_directories(dir);
    CollectApartment(dir + "/data.h5", o4a::sim::SimulatorOptions{}, 2, 40);
    const auto data = o4a::DatasetReader::Open(dir + "/data.h5");
    o4a::learn::LocalTrainOptions lo;
    lo.steps = 1;
    lo.batch_size = 8;
    o4a::learn::TrainLocal(data, o4a::learn::ModelOptions{}, lo, dir, "", false, nullptr);
    auto m = o4a::learn::Models::Load(dir);
    const auto e = o4a::learn::EmbedDataset(*m, data, nullptr);
    const auto g =
        o4a::learn::BuildGraph(*m, e, data, o4a::learn::GraphBuildOptions{}, 1.0, 10.0, nullptr, nullptr);
    o4a::learn::FkTrainOptions fo;
    fo.steps = 1;
    o4a::learn::TrainForwardKinematics(dir, e, g, fo, false, nullptr);
    o4a::learn::GeodesicTrainOptions go;
    go.steps = 1;
    go.sources = 2;
    o4a::learn::TrainGeodesic(dir, e, g, go, false, nullptr);
    o4a::learn::SetTorchThreads(1);
    return std::shared_ptr<const o4a::learn::Models>(o4a::learn::Models::Load(dir));
  }();
  return models;
}

}  // namespace o4a::bench
