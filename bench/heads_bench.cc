// f and p+ heads: o4a's Models path (Eigen matrix-vector for ≤ 8 rows, libtorch above)
// vs libtorch alone, same weights, by batch size (one thread). Navigation evaluates a handful of candidates per step, graph building and
// training evaluate thousands. Builds a bundle with the demo model sizes on the fly.
#include <benchmark/benchmark.h>

#include "bench_bundle.h"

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

BENCHMARK(BM_ForwardKinematics<false>)->Name("fk/models(eigen<=8,torch>8)")->Arg(1)->Arg(3)->Arg(64)->Arg(1024)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ForwardKinematics<true>)->Name("fk/torch")->Arg(1)->Arg(3)->Arg(64)->Arg(1024)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Geodesic<false>)->Name("geodesic/models(eigen<=8,torch>8)")->Arg(1)->Arg(3)->Arg(64)->Arg(1024)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Geodesic<true>)->Name("geodesic/torch")->Arg(1)->Arg(3)->Arg(64)->Arg(1024)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
