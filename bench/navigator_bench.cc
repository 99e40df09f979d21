// Navigation speed on one thread (issue 4 targets): one O4A decision (f on the three
// candidates, p+ and the repulsors over |B| = 1,000, embeddings given) ≤ 1 ms, and a whole
// step including the backbone on two 64×64 views ≤ 10 ms. Demo model sizes.
#include <benchmark/benchmark.h>

#include <random>

#include "bench_bundle.h"
#include "o4a/navigator/navigator.h"

namespace {

std::shared_ptr<o4a::nav::Navigator> FilledNavigator(int buffer) {
  auto latent = o4a::nav::MakeModelsLatent(o4a::bench::DemoSizedBundle(), "apartment");
  o4a::nav::NavigatorOptions options;
  options.buffer_size = buffer;
  options.stop_threshold = 0.0;  // never stop: every call decides
  auto nav = std::make_shared<o4a::nav::Navigator>(std::shared_ptr<const o4a::nav::LatentModel>(std::move(latent)), options);
  std::mt19937 rng(1);
  std::normal_distribution<float> g(0.0f, 1.0f);
  auto random_embedding = [&] {
    o4a::nav::Embedding e(static_cast<std::size_t>(o4a::bench::DemoSizedBundle()->dim()));
    for (auto& v : e) v = g(rng);
    return e;
  };
  nav->ResetWithGoalEmbedding(random_embedding());
  for (int i = 0; i < buffer; ++i) nav->Decide(random_embedding(), false);  // fills B
  return nav;
}

void BM_Decision(benchmark::State& state) {
  o4a::learn::SetTorchThreads(1);
  auto nav = FilledNavigator(static_cast<int>(state.range(0)));
  o4a::nav::Embedding x(static_cast<std::size_t>(o4a::bench::DemoSizedBundle()->dim()), 0.3f);
  for (auto _ : state) benchmark::DoNotOptimize(nav->Decide(x, false));
  state.counters["buffer"] = static_cast<double>(nav->buffer().size());
}
BENCHMARK(BM_Decision)->Arg(500)->Arg(1000)->Unit(benchmark::kMicrosecond);

void BM_StepWithBackbone(benchmark::State& state) {
  o4a::learn::SetTorchThreads(1);
  auto nav = FilledNavigator(1000);
  o4a::Image front(64, 64), back(64, 64);
  std::mt19937 rng(2);
  for (auto& p : front.rgb) p = static_cast<std::uint8_t>(rng());
  for (auto& p : back.rgb) p = static_cast<std::uint8_t>(rng());
  o4a::LaserScan scan;
  scan.range_max = 4.0;
  scan.angle_min = -1.5708;
  scan.angle_increment = 3.14159 / 180;
  scan.ranges.assign(181, 4.0f);
  for (auto _ : state) benchmark::DoNotOptimize(nav->Act(front, back, scan));
}
BENCHMARK(BM_StepWithBackbone)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
