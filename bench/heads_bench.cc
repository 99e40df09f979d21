// f and p+ heads: o4a's Models path (Eigen matrix-vector for ≤ 8 rows, libtorch above)
// vs libtorch alone, same weights, by batch size (one thread); f†'s pair scoring by precision. Navigation
// evaluates a handful of candidates per step, graph building and training evaluate thousands. Builds a bundle
// with the demo model sizes on the fly.
#include <benchmark/benchmark.h>

#include "bench_bundle.h"
#include "o4a/core/ik_class.h"

namespace {

const o4a::learn::Models& Bundle() { return *o4a::bench::DemoSizedBundle(); }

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

// f†'s hidden layers on a graph builder's batch of pairs (first-layer halves given), float32 or
// bfloat16 (graph.scoring; bfloat16 needs AVX512-BF16 to be fast).
template <o4a::learn::Models::Precision kPrecision>
void BM_IkPairScoring(benchmark::State& state) {
  const auto& m = Bundle();
  o4a::learn::TuneAllocatorForTraining();  // as the graph builder does: large blocks stay in the heap
  const int nodes = 1000, pairs = static_cast<int>(state.range(0));
  std::vector<float> x(static_cast<std::size_t>(nodes) * m.dim());
  for (std::size_t k = 0; k < x.size(); ++k) x[k] = static_cast<float>((k * 37 % 101) / 50.0 - 1.0);
  std::vector<float> a(static_cast<std::size_t>(nodes) * m.ik_hidden()), b(a.size()),
      logits(pairs * o4a::kNumIkClasses);
  m.InverseKinematicsHalves(x.data(), nodes, a.data(), b.data());
  std::vector<std::int32_t> i(pairs), j(pairs);
  for (int k = 0; k < pairs; ++k) i[k] = k % nodes, j[k] = (k * 7 + 3) % nodes;
  for (int warm = 0; warm < 3; ++warm)  // the first calls grow the heap and BLAS buffers
    m.InverseKinematicsLogitsFromHalves(a.data(), b.data(), i.data(), j.data(), pairs, logits.data(),
                                        kPrecision);
  for (auto _ : state) {
    m.InverseKinematicsLogitsFromHalves(a.data(), b.data(), i.data(), j.data(), pairs, logits.data(),
                                        kPrecision);
    benchmark::DoNotOptimize(logits.data());
  }
  state.SetItemsProcessed(state.iterations() * pairs);
}

BENCHMARK(BM_IkPairScoring<o4a::learn::Models::Precision::kFloat32>)
    ->Name("ik_pairs/float32")
    ->Arg(65536)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IkPairScoring<o4a::learn::Models::Precision::kBFloat16>)
    ->Name("ik_pairs/bfloat16")
    ->Arg(65536)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ForwardKinematics<false>)
    ->Name("fk/models(eigen<=8,torch>8)")
    ->Arg(1)
    ->Arg(3)
    ->Arg(64)
    ->Arg(1024)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ForwardKinematics<true>)
    ->Name("fk/torch")
    ->Arg(1)
    ->Arg(3)
    ->Arg(64)
    ->Arg(1024)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Geodesic<false>)
    ->Name("geodesic/models(eigen<=8,torch>8)")
    ->Arg(1)
    ->Arg(3)
    ->Arg(64)
    ->Arg(1024)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Geodesic<true>)
    ->Name("geodesic/torch")
    ->Arg(1)
    ->Arg(3)
    ->Arg(64)
    ->Arg(1024)
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
