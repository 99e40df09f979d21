// Navigation speed on one thread, against its targets: one O4A decision (f on the three
// candidates, p+ and the repulsors over |B| = 1,000, embeddings given) ≤ 1 ms, and a whole
// step including the backbone on two 64×64 views ≤ 10 ms. Demo model sizes. Also o4a_graph's
// decision, its attractor read off a graph of the demo's size (20,000 nodes, ~350,000 edges).
#include <benchmark/benchmark.h>

#include "bench_bundle.h"
#include "o4a/core/rng.h"
#include "o4a/navigator/graph_attractor.h"
#include "o4a/navigator/navigator.h"

namespace {

std::shared_ptr<const o4a::nav::LatentModel> DemoLatent() {
  return o4a::nav::MakeModelsLatent(o4a::bench::DemoSizedBundle(), "apartment");
}

std::shared_ptr<o4a::nav::Navigator> FilledNavigator(
    int buffer, std::shared_ptr<const o4a::nav::LatentModel> latent = DemoLatent()) {
  o4a::nav::NavigatorOptions options;
  options.buffer_size = buffer;
  options.stop_threshold = 0.0;  // never stop: every call decides
  auto nav = std::make_shared<o4a::nav::Navigator>(std::move(latent), options);
  o4a::Rng rng(1);
  auto random_embedding = [&] {
    o4a::nav::Embedding e(static_cast<std::size_t>(o4a::bench::DemoSizedBundle()->dim()));
    for (auto& v : e) v = static_cast<float>(rng.Normal());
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

// A graph of the demo's size: random node embeddings, the chain, and 16 random closures a node.
std::shared_ptr<const o4a::nav::AttractorGraph> DemoSizedAttractorGraph() {
  const int n = 20000, dim = o4a::bench::DemoSizedBundle()->dim();
  o4a::Rng rng(3);
  std::vector<float> nodes(static_cast<std::size_t>(n) * dim);
  for (auto& v : nodes) v = static_cast<float>(rng.Normal());
  std::vector<o4a::GraphEdge> edges;
  for (int i = 0; i < n; ++i) {
    if (i + 1 < n) edges.push_back({i, i + 1, 2.0f, 1, true});
    for (int k = 0; k < 16; ++k)
      edges.push_back({i, static_cast<std::int32_t>(rng.UniformInt(n)),
                       2.0f + static_cast<float>(std::abs(rng.Normal())),
                       static_cast<std::int8_t>(rng.UniformInt(4)), false});
  }
  const auto plan = o4a::nav::MakePlanGraph(std::make_shared<o4a::ConnectivityGraph>(n, std::move(edges)),
                                            std::move(nodes), dim);
  return o4a::nav::MakeAttractorGraph(plan, 8.0, /*neighbours=*/8);
}

void BM_GraphAttractorDecision(benchmark::State& state) {
  o4a::learn::SetTorchThreads(1);
  auto model = std::make_shared<o4a::nav::GraphAttractorModel>(DemoLatent(), DemoSizedAttractorGraph());
  auto nav = FilledNavigator(1000, model);  // the goal's Dijkstra runs once, while B fills
  o4a::nav::Embedding x(static_cast<std::size_t>(o4a::bench::DemoSizedBundle()->dim()), 0.3f);
  for (auto _ : state) benchmark::DoNotOptimize(nav->Decide(x, false));
}
BENCHMARK(BM_GraphAttractorDecision)->Unit(benchmark::kMicrosecond);

// Per goal: localise it and run Dijkstra on the turned-around graph.
void BM_GraphAttractorNewGoal(benchmark::State& state) {
  const auto graph = DemoSizedAttractorGraph();
  const auto latent = DemoLatent();
  o4a::nav::Embedding x(static_cast<std::size_t>(latent->dim()), 0.3f), goal(x.size());
  float out = 0;
  int round = 0;
  for (auto _ : state) {
    o4a::nav::GraphAttractorModel model(latent, graph);
    goal[0] = static_cast<float>(++round);  // a goal unlike the last
    model.Attractor(x.data(), 1, goal, &out);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_GraphAttractorNewGoal)->Unit(benchmark::kMillisecond);

void BM_StepWithBackbone(benchmark::State& state) {
  o4a::learn::SetTorchThreads(1);
  auto nav = FilledNavigator(1000);
  o4a::Image front(64, 64), back(64, 64);
  o4a::Rng rng(2);
  for (auto& p : front.rgb) p = static_cast<std::uint8_t>(rng.NextU64());
  for (auto& p : back.rgb) p = static_cast<std::uint8_t>(rng.NextU64());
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
