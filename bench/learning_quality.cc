// Test-side quality report of a trained pipeline against ground truth (issue 3 targets):
//   learning_quality DATA.h5 BUNDLE GRAPH.h5 EMBEDDINGS.h5 [MAPS_DIR]
// prints JSON: loop-closure precision of E_p (poses ≤ 0.25 m and ≤ 15° apart, with a
// small tolerance), and the Spearman correlation of p+ with true geodesic distance on
// random frame pairs. learn/ never sees poses; only this program does.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "o4a/core/connectivity_graph.h"
#include "o4a/core/dataset.h"
#include "o4a/core/embeddings_file.h"
#include "o4a/core/rng.h"
#include "o4a/learn/models.h"
#include "o4a/sim/map_loader.h"
#include "o4a/sim/simulator.h"

namespace {

std::vector<double> Ranks(const std::vector<double>& v) {
  std::vector<size_t> idx(v.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (size_t i = 0; i < idx.size();) {
    size_t j = i;
    while (j + 1 < idx.size() && v[idx[j + 1]] == v[idx[i]]) ++j;
    for (size_t k = i; k <= j; ++k) r[idx[k]] = 0.5 * (i + j);
    i = j + 1;
  }
  return r;
}

double Spearman(const std::vector<double>& a, const std::vector<double>& b) {
  const auto ra = Ranks(a), rb = Ranks(b);
  const double ma = std::accumulate(ra.begin(), ra.end(), 0.0) / ra.size();
  const double mb = std::accumulate(rb.begin(), rb.end(), 0.0) / rb.size();
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < ra.size(); ++i) {
    sab += (ra[i] - ma) * (rb[i] - mb);
    saa += (ra[i] - ma) * (ra[i] - ma);
    sbb += (rb[i] - mb) * (rb[i] - mb);
  }
  return sab / std::sqrt(saa * sbb);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: %s DATA.h5 BUNDLE GRAPH.h5 EMBEDDINGS.h5 [MAPS_DIR]\n", argv[0]);
    return 2;
  }
  const std::string maps_dir = argc > 5 ? argv[5] : std::string(O4A_SOURCE_DIR) + "/maps";
  const auto data = o4a::DatasetReader::Open(argv[1]);
  const auto models = o4a::learn::Models::Load(argv[2]);
  const auto graph = o4a::ReadGraphH5(argv[3]);
  const auto emb = o4a::ReadEmbeddings(argv[4]);
  std::vector<o4a::Pose2> poses;
  for (int e = 0; e < static_cast<int>(data.environments().size()); ++e) {
    const auto p = data.GroundTruthPoses(e);
    poses.insert(poses.end(), p.begin(), p.end());
  }
  // Loop closures: edges beyond the chain.
  std::int64_t closures = 0, true_closures = 0;
  const double max_d = 0.25 + 0.05, max_a = o4a::DegToRad(15.0 + 2.0);
  for (const auto& e : graph.Edges()) {
    if (e.chain) continue;
    ++closures;
    const auto &a = poses[e.source], &b = poses[e.target];
    if (o4a::Distance(a.position(), b.position()) <= max_d && std::abs(o4a::WrapAngle(a.theta - b.theta)) <= max_a)
      ++true_closures;
  }
  std::printf("{\n  \"closure_edges\": %lld,\n  \"closure_precision\": %.4f", static_cast<long long>(closures),
              closures ? static_cast<double>(true_closures) / closures : 0.0);
  // p+ against the true geodesic on random pairs of each environment.
  for (int env = 0; env < static_cast<int>(data.environments().size()); ++env) {
    const auto& info = data.environments()[env];
    const int g = models->GeodesicIndex(info.name);
    if (g < 0) continue;
    const o4a::sim::World world(o4a::sim::ResolveMap(info.map_spec, maps_dir), o4a::sim::SimulatorOptions{}, info.map_spec);
    o4a::Rng rng(7);
    const std::int64_t off = data.GlobalOffset(env), n = data.NumFrames(env);
    std::vector<double> predicted, truth;
    std::vector<float> xs(models->dim()), xt(models->dim());
    for (int k = 0; k < 2000; ++k) {
      const std::int64_t s = off + static_cast<std::int64_t>(rng.UniformInt(n)), t = off + static_cast<std::int64_t>(rng.UniformInt(n));
      const double d = world.oracle().Distance(poses[s].position(), poses[t].position());
      if (!std::isfinite(d)) continue;
      float p = 0;
      models->Geodesic(g, emb.row(s), emb.row(t), 1, &p);
      predicted.push_back(p);
      truth.push_back(d);
    }
    std::printf(",\n  \"geodesic_spearman_%s\": %.4f", info.name.c_str(), Spearman(predicted, truth));
  }
  std::printf("\n}\n");
  return 0;
}
