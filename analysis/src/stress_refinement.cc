#include "o4a/analysis/stress_refinement.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "o4a/core/errors.h"
#include "o4a/core/rng.h"
#include "o4a/core/shuffle.h"
#include "o4a/core/statistics.h"
#include "o4a/core/threads.h"

namespace o4a::analysis {
namespace {

struct Pair {
  std::int32_t i, j;
  double d;
};

struct PairResidual {
  double d, sqrt_w;
  template <typename T>
  bool operator()(const T* a, const T* b, T* r) const {
    const T dx = a[0] - b[0], dy = a[1] - b[1];
    // sqrt(x + eps) keeps the derivative finite when two points coincide.
    r[0] = T(sqrt_w) * (sqrt(dx * dx + dy * dy + T(1e-12)) - T(d));
    return true;
  }
};

double Length(const PointTable& y, std::int32_t i, std::int32_t j) {
  return std::hypot(y.at(i, 0) - y.at(j, 0), y.at(i, 1) - y.at(j, 1));
}

double Stress(const PointTable& y, const std::vector<Pair>& pairs, double power) {
  double num = 0, den = 0;
  for (const auto& p : pairs) {
    const double w = std::pow(p.d, -power), e = Length(y, p.i, p.j) - p.d;
    num += w * e * e;
    den += w * p.d * p.d;
  }
  return std::sqrt(num / std::max(den, 1e-300));
}

}  // namespace

bool StressOptions::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (landmarks < 1 || pairs_per_node < 0) return fail("landmarks must be ≥ 1 and pairs_per_node ≥ 0");
  if (robust_scale <= 0) return fail("robust_scale must be positive");
  if (max_iterations < 1) return fail("max_iterations must be ≥ 1");
  return true;
}

std::string StressSummary::BriefReport() const {
  std::ostringstream s;
  s.precision(4);
  s << "stress refinement: " << pairs << " pairs, normalised stress " << initial_stress << " -> "
    << final_stress << " in " << iterations << " iterations";
  return s.str();
}

StressSummary RefineStress(const NeighborGraph& graph, PointTable* embedding, const StressOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("stress options", "", why);
  PointTable& y = *embedding;
  if (y.cols != 2 || y.rows != graph.num_nodes)
    throw InputError("stress refinement", "", "needs a 2-D embedding with one row per graph node");
  const std::int32_t n = graph.num_nodes;
  Rng rng(options.seed);
  std::vector<std::int32_t> sources(static_cast<std::size_t>(std::min(n, options.landmarks)));
  {
    std::vector<std::int32_t> all(static_cast<std::size_t>(n));
    for (std::int32_t i = 0; i < n; ++i) all[i] = i;
    Shuffle(&rng, &all);
    std::copy(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(sources.size()), sources.begin());
  }
  const std::vector<float> rows = ShortestPathRows(graph, sources, options.threads);
  std::vector<Pair> pairs;
  for (std::int32_t u = 0; u < n; ++u)
    for (std::int64_t k = graph.offsets[u]; k < graph.offsets[u + 1]; ++k)
      if (graph.targets[k] > u && graph.weights[k] > 0)
        pairs.push_back({u, graph.targets[k], graph.weights[k]});
  for (std::int32_t u = 0; u < n; ++u)
    for (int p = 0; p < options.pairs_per_node; ++p) {
      const auto s = static_cast<std::size_t>(rng.UniformInt(sources.size()));
      const float d = rows[s * n + u];
      if (std::isfinite(d) && d > 0 && sources[s] != u) pairs.push_back({u, sources[s], d});
    }
  if (pairs.empty()) throw InputError("stress refinement", "", "the graph has no usable pairs");

  // Fit the scale first (the least-squares optimal factor for weighted stress).
  double num = 0, den = 0;
  for (const auto& p : pairs) {
    const double w = std::pow(p.d, -options.weight_power), l = Length(y, p.i, p.j);
    num += w * l * p.d;
    den += w * l * l;
  }
  if (den > 0)
    for (double& v : y.values) v *= num / den;

  StressSummary summary;
  summary.pairs = static_cast<std::int64_t>(pairs.size());
  summary.initial_stress = Stress(y, pairs, options.weight_power);
  std::vector<double> distances;
  for (const auto& p : pairs) distances.push_back(p.d);
  const double knee = options.robust_scale * Quantile(distances, 0.5);

  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  ceres::CauchyLoss loss(knee);
  for (const auto& p : pairs)
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PairResidual, 1, 2, 2>(
                                 new PairResidual{p.d, std::sqrt(std::pow(p.d, -options.weight_power))}),
                             &loss, &y.values[static_cast<std::size_t>(p.i) * 2],
                             &y.values[static_cast<std::size_t>(p.j) * 2]);
  ceres::Solver::Options solver;
  solver.max_num_iterations = options.max_iterations;
  solver.linear_solver_type = ceres::CGNR;
  solver.num_threads = ThreadsOrAllCores(options.threads);
  ceres::Solver::Summary ceres_summary;
  ceres::Solve(solver, &problem, &ceres_summary);
  summary.iterations = static_cast<int>(ceres_summary.iterations.size());
  summary.final_stress = Stress(y, pairs, options.weight_power);
  return summary;
}

}  // namespace o4a::analysis
