// One training step of each learning stage, phase by phase, at the navigation recipe's settings
// (configs/long.yaml), and this CPU's peak: matrix products and a convolution in float32 and
// bfloat16. With the FLOPs of h's step it says how far training is from the machine's limit.
// Builds a small dataset on the fly (the default map, 64×64 views); models are freshly
// initialised, which does not change a step's cost.
// Times are wall clock (torch runs on every core). Rate counters: FLOP/s of h's forward pass and
// of its step (forward + backward, the backward counted as twice the forward), and the peaks'.
//   o4a_training_step_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>

#include "../learn/src/augmentation.h"  // internal: the pieces of a step
#include "../learn/src/backbone.h"
#include "../learn/src/embedding_rows.h"
#include "../learn/src/forward_kinematics.h"
#include "../learn/src/frame_store.h"
#include "../learn/src/geodesic_regressor.h"
#include "../learn/src/inverse_kinematics.h"
#include "../learn/src/local_batch.h"
#include "../learn/src/local_objective.h"
#include "../learn/src/mined_revisits.h"
#include "../learn/src/training_log.h"
#include "bench_bundle.h"
#include "o4a/core/config.h"
#include "o4a/core/dataset.h"
#include "o4a/learn/torch_runtime.h"
#include "o4a/sim/explorer.h"
#include "o4a/sim/map_loader.h"

namespace {

namespace fs = std::filesystem;
using namespace o4a;
using namespace o4a::learn;

// The recipe's options, a dataset of 20 trajectories × 100 frames, h, f†, their optimiser.
struct Setup {
  Config config = Config::Load(std::string(O4A_SOURCE_DIR) + "/configs/long.yaml");
  ModelOptions model = ModelOptions::FromConfig(config);
  LocalTrainOptions local = LocalTrainOptions::FromConfig(config);
  std::string dir = (fs::temp_directory_path() / "o4a_training_step_bench").string();
  std::unique_ptr<FrameStore> store;
  std::vector<std::int64_t> anchors;
  StepSizes steps;
  BackboneNet backbone{nullptr};
  IkNet ik{nullptr};
  std::unique_ptr<torch::optim::Adam> optimizer;
  std::unique_ptr<Augmenter> augment;
  std::unique_ptr<LocalBatchSampler> sampler;
  RevisitPool pool;

  Setup() {
    fs::remove_all(dir);
    fs::create_directories(dir);
    o4a::bench::CollectApartment(dir + "/data.h5", sim::SimulatorOptions::FromConfig(config), 20, 100);
    const auto data = DatasetReader::Open(dir + "/data.h5");
    store = std::make_unique<FrameStore>(LoadFrames(data, model.image_width, model.image_height));
    for (std::int32_t f = 0; f + 1 < store->size(); ++f)
      if (store->actions[f] >= 0 && store->trajectory[f] == store->trajectory[f + 1]) anchors.push_back(f);
    steps = StepSizesOf(data);
    SetTorchThreads(0);
    TuneAllocatorForTraining();
    torch::manual_seed(0);
    backbone = BackboneNet(model);
    ik = IkNet(model);
    std::vector<torch::Tensor> params = backbone->parameters();
    for (auto& p : ik->parameters()) params.push_back(p);
    optimizer = std::make_unique<torch::optim::Adam>(params, torch::optim::AdamOptions(local.learning_rate));
    augment = std::make_unique<Augmenter>(model.image_height, model.image_width, 0);
    sampler = std::make_unique<LocalBatchSampler>(*store, anchors, local, steps);
    const RevisitSearch search{local.hard_negative_max_offset,
                               local.revisit_radius,
                               steps,
                               {local.label_tolerance_m, DegToRad(local.label_tolerance_deg)}};
    pool = PoolOf(MineRevisits(
        backbone, ik, *store, *store, search, local.revisit_far_m, nullptr, [](std::int32_t) { return true; },
        false));
    backbone->train();
    ik->train();
  }
  LocalBatch Batch(Rng& rng) const { return sampler->Draw(rng, pool); }
  torch::Tensor Views(const LocalBatch& b, Rng& rng) const {
    return augment->Views(store->images, b.frames, rng);
  }
};

Setup& S() {
  static Setup s;
  return s;
}

// FLOPs of h's forward pass on `n` pairs of views (2 · multiply-adds of its convolutions and
// linear layers), by running its layers one by one on a zero batch.
double BackboneForwardFlops(BackboneNet& h, std::int64_t n, int height, int width) {
  torch::NoGradGuard no_grad;
  double flops = 0;
  const auto count = [&](torch::nn::Module& m, const torch::Tensor& in, const torch::Tensor& out) {
    if (auto* conv = m.as<torch::nn::Conv2d>()) {
      const auto& w = conv->weight;
      flops += 2.0 * out.numel() * w.size(1) * w.size(2) * w.size(3);
    } else if (auto* conv1 = m.as<torch::nn::Conv1d>()) {
      const auto& w = conv1->weight;
      flops += 2.0 * out.numel() * w.size(1) * w.size(2);
    } else if (auto* fc = m.as<torch::nn::Linear>()) {
      flops += 2.0 * in.size(0) * fc->weight.size(0) * fc->weight.size(1);
    }
  };
  torch::Tensor x = torch::zeros({2 * n, 3, height, width});
  for (const auto& layer : h->encoder->children()) {
    const torch::Tensor y = layer->as<torch::nn::Conv2d>() ? layer->as<torch::nn::Conv2d>()->forward(x)
                            : layer->as<torch::nn::ReLU>() ? torch::relu(x)
                                                           : x;
    count(*layer, x, y);
    x = y;
  }
  x = x.flatten(1);
  count(*h->encoder_out, x, h->encoder_out(x));
  torch::Tensor f = torch::zeros({n, 2, h->feature_dim});
  for (const auto& layer : h->fusion->children()) {
    const torch::Tensor y = layer->as<torch::nn::Conv1d>()    ? layer->as<torch::nn::Conv1d>()->forward(f)
                            : layer->as<torch::nn::ReLU>()    ? torch::relu(f)
                            : layer->as<torch::nn::Flatten>() ? f.flatten(1)
                                                              : f;
    count(*layer, f, y);
    f = y;
  }
  count(*h->out, f, h->out(f));
  return flops;
}

// --- train_local (h + f†), phase by phase ----------------------------------------------------

void BM_LocalSample(benchmark::State& state) {
  Rng rng(1);
  for (auto _ : state) benchmark::DoNotOptimize(S().Batch(rng));
}

// The batch's views gathered, converted and augmented in one pass, as train_local does.
void BM_LocalViews(benchmark::State& state) {
  Rng rng(1);
  const LocalBatch b = S().Batch(rng);
  for (auto _ : state) benchmark::DoNotOptimize(S().Views(b, rng));
  state.counters["frames"] = static_cast<double>(b.frames.size());
}

// The same in torch operations (gather, convert, augment each camera, concatenate): the peer.
void BM_LocalViewsInTorch(benchmark::State& state) {
  Rng rng(1);
  const LocalBatch b = S().Batch(rng);
  for (auto _ : state) {
    const auto front = S().augment->Apply(CameraImages(*S().store, b.frames, 0), rng);
    const auto back = S().augment->Apply(CameraImages(*S().store, b.frames, 1), rng);
    benchmark::DoNotOptimize(torch::cat({front, back}).contiguous(at::MemoryFormat::ChannelsLast));
  }
}

// The step's loss as train_local computes it: h and f† under bfloat16 autocast when `bfloat16`.
torch::Tensor StepLoss(const LocalBatch& b, const torch::Tensor& views, bool bfloat16) {
  const BFloat16Autocast autocast(bfloat16);
  return LocalObjective(S().ik, S().backbone->ForwardViews(views).to(torch::kFloat32), b, *S().store,
                        S().local, S().steps)
      .total;
}

// The benchmarks with an argument take the precision: /0 float32, /1 bfloat16 (autocast).
bool BFloat16Arg(const benchmark::State& state) { return state.range(0) == 1; }

// h's forward pass and the loss (graph kept, as in training), without the backward pass.
void BM_LocalForward(benchmark::State& state) {
  Rng rng(1);
  const LocalBatch b = S().Batch(rng);
  const auto views = S().Views(b, rng);
  for (auto _ : state) benchmark::DoNotOptimize(StepLoss(b, views, BFloat16Arg(state)));
  const auto n = static_cast<std::int64_t>(b.frames.size());
  state.counters["h_fwd_flops"] =
      benchmark::Counter(BackboneForwardFlops(S().backbone, n, S().model.image_height, S().model.image_width),
                         benchmark::Counter::kIsIterationInvariantRate);
}

// Forward, loss and backward (no optimiser step): the backward's share is this minus the above.
void BM_LocalForwardBackward(benchmark::State& state) {
  Rng rng(1);
  const LocalBatch b = S().Batch(rng);
  const auto views = S().Views(b, rng);
  for (auto _ : state) {
    S().optimizer->zero_grad();
    StepLoss(b, views, BFloat16Arg(state)).backward();
  }
  // The usual estimate: the backward pass costs twice the forward.
  const auto n = static_cast<std::int64_t>(b.frames.size());
  state.counters["h_step_flops"] = benchmark::Counter(
      3 * BackboneForwardFlops(S().backbone, n, S().model.image_height, S().model.image_width),
      benchmark::Counter::kIsIterationInvariantRate);
}

void BM_LocalOptimiserStep(benchmark::State& state) {
  Rng rng(1);
  const LocalBatch b = S().Batch(rng);
  const auto views = S().Views(b, rng);
  S().optimizer->zero_grad();
  StepLoss(b, views, false).backward();
  for (auto _ : state) S().optimizer->step();
}

// The whole step as train_local runs it (without the cosine schedule's rate update).
void BM_LocalStep(benchmark::State& state) {
  Rng rng(1);
  for (auto _ : state) {
    const LocalBatch b = S().Batch(rng);
    const auto views = S().Views(b, rng);
    S().optimizer->zero_grad();
    StepLoss(b, views, BFloat16Arg(state)).backward();
    S().optimizer->step();
  }
}

// One mining of revisits: every frame of the dataset through h, then the search (per frame).
void BM_LocalMining(benchmark::State& state) {
  const LocalTrainOptions& o = S().local;
  const RevisitSearch search{o.hard_negative_max_offset,
                             o.revisit_radius,
                             S().steps,
                             {o.label_tolerance_m, DegToRad(o.label_tolerance_deg)}};
  for (auto _ : state)
    benchmark::DoNotOptimize(MineRevisits(
        S().backbone, S().ik, *S().store, *S().store, search, o.revisit_far_m, nullptr,
        [](std::int32_t) { return true; }, BFloat16Arg(state)));
  S().backbone->train();
  state.counters["frames"] = static_cast<double>(S().store->size());
}

void BM_LocalCheckpoint(benchmark::State& state) {
  const std::string path = S().dir + "/checkpoints/local.pt";
  Checkpoint c;
  for (auto _ : state)
    SaveCheckpoint(path, {{"backbone", S().backbone.get()}, {"ik", S().ik.get()}}, *S().optimizer, c);
}

// --- the heads on cached embeddings: one step at the recipe's batch sizes --------------------

template <typename Net, typename Loss>
void HeadStep(benchmark::State& state, Net& net, int batch, const Loss& loss_of) {
  torch::optim::Adam optimizer(net->parameters(), torch::optim::AdamOptions(5e-4));
  const int dim = S().model.embedding_dim;
  const auto x = torch::randn({batch, dim}), y = torch::randn({batch, dim});
  for (auto _ : state) {
    optimizer.zero_grad();
    loss_of(x, y).backward();
    optimizer.step();
  }
}

void BM_IkRefineStep(benchmark::State& state) {
  IkNet ik(S().model);
  const int batch = IkRefineOptions::FromConfig(S().config).batch_size;
  const auto labels = torch::randint(0, kNumIkClasses, {batch}, torch::kInt64);
  HeadStep(state, ik, batch, [&](const torch::Tensor& x, const torch::Tensor& y) {
    return torch::nn::functional::cross_entropy(ik->forward(x, y), labels);
  });
}

void BM_FkStep(benchmark::State& state) {
  FkNet fk(S().model);
  const int batch = FkTrainOptions::FromConfig(S().config).batch_size;
  const auto actions = torch::randint(0, kNumActions, {batch}, torch::kInt64);
  HeadStep(state, fk, batch, [&](const torch::Tensor& x, const torch::Tensor& y) {
    return torch::mse_loss(fk->forward(x, actions), y);
  });
}

// As train_geodesic computes it: each pair joins a node to one of the round's sources, whose
// codes are computed once a step.
void BM_GeodesicStep(benchmark::State& state) {
  GeodesicNet p(S().model);
  const auto o = GeodesicTrainOptions::FromConfig(S().config);
  const auto labels = torch::rand({o.batch_size}) * 10;
  const auto sources = torch::randn({o.sources, S().model.embedding_dim});
  const auto source_of = torch::randint(0, o.sources, {o.batch_size}, torch::kInt64);
  const auto signs = torch::randint(0, 2, {o.batch_size, 1}).mul(2).sub(1).to(torch::kFloat32);
  HeadStep(state, p, o.batch_size, [&](const torch::Tensor&, const torch::Tensor& nodes) {
    const BFloat16Autocast autocast(BFloat16Arg(state));
    const auto difference = p->Code(sources).index_select(0, source_of) - p->Code(nodes);
    return torch::mse_loss(
        p->FromCodeDifference(signs.to(difference.scalar_type()) * difference).to(torch::kFloat32), labels);
  });
}

// --- this CPU's peak ------------------------------------------------------------------------

template <bool kBFloat16>
void BM_PeakMatmul(benchmark::State& state) {
  const std::int64_t n = state.range(0);
  const auto dtype = kBFloat16 ? torch::kBFloat16 : torch::kFloat32;
  const auto a = torch::randn({n, n}).to(dtype), b = torch::randn({n, n}).to(dtype);
  for (auto _ : state) benchmark::DoNotOptimize(torch::mm(a, b));
  state.counters["flops"] =
      benchmark::Counter(2.0 * n * n * n, benchmark::Counter::kIsIterationInvariantRate);
}

// A convolution of h's shape class (3×3, 64 channels, 32×32) on a batch of 256.
template <bool kBFloat16>
void BM_PeakConv(benchmark::State& state) {
  const auto dtype = kBFloat16 ? torch::kBFloat16 : torch::kFloat32;
  const auto x = torch::randn({256, 64, 32, 32}).to(dtype), w = torch::randn({64, 64, 3, 3}).to(dtype);
  for (auto _ : state) benchmark::DoNotOptimize(torch::conv2d(x, w, {}, 1, 1));
  state.counters["flops"] =
      benchmark::Counter(2.0 * 256 * 64 * 32 * 32 * 64 * 9, benchmark::Counter::kIsIterationInvariantRate);
}

}  // namespace

BENCHMARK(BM_LocalSample)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_LocalViews)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_LocalViewsInTorch)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_LocalForward)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_LocalForwardBackward)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_LocalOptimiserStep)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_LocalStep)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_LocalMining)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);
BENCHMARK(BM_LocalCheckpoint)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_IkRefineStep)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FkStep)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_GeodesicStep)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PeakMatmul<false>)->Arg(1024)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PeakMatmul<true>)->Arg(1024)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PeakConv<false>)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PeakConv<true>)->Unit(benchmark::kMillisecond)->UseRealTime();
// The dataset and the models are built before the first benchmark, so that none of it is timed.
int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  S();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
