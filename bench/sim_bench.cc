// Simulator speed: one observation (two views + scan) and one geodesic field, on the
// default built-in map, one thread.
#include <benchmark/benchmark.h>

#include "o4a/core/rng.h"
#include "o4a/sim/map_loader.h"
#include "o4a/sim/simulator.h"

namespace {

const o4a::sim::World& Apartment(int size) {
  static std::map<int, std::unique_ptr<o4a::sim::World>> worlds;
  auto& w = worlds[size];
  if (!w) {
    o4a::sim::SimulatorOptions o;
    o.camera.width = o.camera.height = size;
    w = std::make_unique<o4a::sim::World>(
        o4a::sim::LoadMapServerYaml(std::string(O4A_SOURCE_DIR) + "/maps/apartment.yaml"), o, "apartment");
  }
  return *w;
}

void BM_Observation(benchmark::State& state) {
  const auto& world = Apartment(static_cast<int>(state.range(0)));
  o4a::sim::Simulator sim(world);
  o4a::Rng rng(1);
  o4a::Observation obs;
  const auto& g = world.space().geometry;
  std::vector<o4a::Pose2> poses;
  while (poses.size() < 256) {
    const o4a::Point2 p{g.origin.x + rng.Uniform() * g.width * g.resolution,
                        g.origin.y + rng.Uniform() * g.height * g.resolution};
    if (world.space().IsNavigable(p)) poses.push_back({p.x, p.y, rng.Uniform(-3.14, 3.14)});
  }
  size_t k = 0;
  for (auto _ : state) {
    sim.Teleport(poses[k++ % poses.size()]);
    sim.Observe(&obs);
    benchmark::DoNotOptimize(obs.front.rgb.data());
  }
}
BENCHMARK(BM_Observation)->Arg(64)->Arg(96)->Unit(benchmark::kMicrosecond);

void BM_GeodesicField(benchmark::State& state) {
  const auto& world = Apartment(64);
  for (auto _ : state) benchmark::DoNotOptimize(world.oracle().FieldFrom({1.0, 1.0}).max_reached());
}
BENCHMARK(BM_GeodesicField)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
