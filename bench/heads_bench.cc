// f and p+ heads: o4a's Models path (Eigen matrix-vector for ≤ 8 rows, libtorch above)
// vs libtorch alone, same weights, by batch size (one thread). Navigation evaluates a handful of candidates per step, graph building and
// training evaluate thousands. Builds a bundle with the demo model sizes on the fly.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "o4a/core/dataset.h"
#include "o4a/learn/graph_builder.h"
#include "o4a/learn/models.h"
#include "o4a/learn/torch_runtime.h"
#include "o4a/learn/train_heads.h"
#include "o4a/learn/train_local.h"
#include "o4a/sim/explorer.h"
#include "o4a/sim/map_loader.h"

namespace {

const o4a::learn::Models& Bundle() {
  static std::unique_ptr<o4a::learn::Models> models = [] {
    namespace fs = std::filesystem;
    const std::string dir = (fs::temp_directory_path() / "o4a_heads_bench").string();
    fs::remove_all(dir);
    fs::create_directories(dir);
    o4a::sim::SimulatorOptions so;
    const o4a::sim::World world(o4a::sim::LoadMapServerYaml(std::string(O4A_SOURCE_DIR) + "/maps/apartment.yaml"), so,
                                "apartment");
    {
      o4a::DatasetWriter w(dir + "/data.h5", "");
      w.BeginEnvironment(o4a::sim::MakeEnvironmentInfo("apartment", "apartment", so, 1));
      o4a::sim::CollectOptions c;
      c.trajectories = 2;
      c.explorer.steps = 40;
      o4a::sim::CollectEnvironment(world, c, 1, &w, nullptr);
      w.EndEnvironment();
      w.Finish();
    }
    const auto data = o4a::DatasetReader::Open(dir + "/data.h5");
    o4a::learn::LocalTrainOptions lo;
    lo.steps = 1;
    lo.batch_size = 8;
    o4a::learn::TrainLocal(data, o4a::learn::ModelOptions{}, lo, dir, "", false, nullptr);
    auto m = o4a::learn::Models::Load(dir);
    const auto e = o4a::learn::EmbedDataset(*m, data, nullptr);
    const auto g = o4a::learn::BuildGraph(*m, e, data, o4a::learn::GraphBuildOptions{}, 1.0, 10.0, nullptr, nullptr);
    o4a::learn::FkTrainOptions fo;
    fo.steps = 1;
    o4a::learn::TrainForwardKinematics(dir, e, g, fo, false, nullptr);
    o4a::learn::GeodesicTrainOptions go;
    go.steps = 1;
    go.sources = 2;
    o4a::learn::TrainGeodesic(dir, e, g, go, false, nullptr);
    o4a::learn::SetTorchThreads(1);
    return o4a::learn::Models::Load(dir);
  }();
  return *models;
}

template <bool kTorch>
void BM_ForwardKinematics(benchmark::State& state) {
  const auto& m = Bundle();
  const int n = static_cast<int>(state.range(0));
  std::vector<float> x(n * m.dim(), 0.1f), out(x.size());
  std::vector<std::int8_t> a(n, 1);
  for (auto _ : state) {
    if (kTorch)
      m.ForwardKinematicsTorch(x.data(), a.data(), n, out.data());
    else
      m.ForwardKinematics(x.data(), a.data(), n, out.data());
    benchmark::DoNotOptimize(out.data());
  }
}

template <bool kTorch>
void BM_Geodesic(benchmark::State& state) {
  const auto& m = Bundle();
  const int n = static_cast<int>(state.range(0));
  std::vector<float> xs(n * m.dim(), 0.1f), xt(xs.size(), -0.2f), out(n);
  for (auto _ : state) {
    if (kTorch)
      m.GeodesicTorch(0, xs.data(), xt.data(), n, out.data());
    else
      m.Geodesic(0, xs.data(), xt.data(), n, out.data());
    benchmark::DoNotOptimize(out.data());
  }
}

BENCHMARK(BM_ForwardKinematics<false>)->Name("fk/models(eigen<=8,torch>8)")->Arg(1)->Arg(3)->Arg(64)->Arg(1024)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ForwardKinematics<true>)->Name("fk/torch")->Arg(1)->Arg(3)->Arg(64)->Arg(1024)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Geodesic<false>)->Name("geodesic/models(eigen<=8,torch>8)")->Arg(1)->Arg(3)->Arg(64)->Arg(1024)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Geodesic<true>)->Name("geodesic/torch")->Arg(1)->Arg(3)->Arg(64)->Arg(1024)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
