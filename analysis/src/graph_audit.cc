#include "o4a/analysis/graph_audit.h"

#include <algorithm>
#include <cmath>
#include <nanoflann.hpp>
#include <sstream>
#include <unordered_set>

#include "o4a/core/errors.h"
#include "o4a/core/rng.h"
#include "o4a/core/statistics.h"

namespace o4a::analysis {
namespace {

struct PositionCloud {
  const std::vector<Pose2>& poses;
  const std::vector<std::int32_t>& ids;  // the nodes of one environment
  std::size_t kdtree_get_point_count() const { return ids.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t d) const {
    return d == 0 ? poses[ids[i]].x : poses[ids[i]].y;
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};
using PositionTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PositionCloud>,
                                                         PositionCloud, 2, std::uint32_t>;

double AngleDeg(const Pose2& a, const Pose2& b) { return std::abs(RadToDeg(WrapAngle(a.theta - b.theta))); }

std::uint64_t PairKey(std::int32_t u, std::int32_t v) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(u)) << 32) | static_cast<std::uint32_t>(v);
}

}  // namespace

const char* EdgeClassName(EdgeClass c) {
  switch (c) {
    case EdgeClass::kChain:
      return "chain";
    case EdgeClass::kClosure:
      return "closure";
    case EdgeClass::kNearMiss:
      return "near_miss";
    case EdgeClass::kSpurious:
      return "spurious";
    case EdgeClass::kWormhole:
      return "wormhole";
  }
  return "?";
}

bool GraphAuditOptions::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  // Written so that NaN fails every test.
  const auto finite = [](double x) { return std::isfinite(x); };
  if (!(closure_distance_m > 0 && closure_angle_deg > 0 && tolerance_m >= 0 && tolerance_deg >= 0) ||
      !finite(closure_distance_m) || !finite(closure_angle_deg) || !finite(tolerance_m) ||
      !finite(tolerance_deg))
    return fail("closure distance/angle must be positive and tolerances ≥ 0 (finite)");
  if (!(near_miss_distance_m >= closure_distance_m && near_miss_angle_deg >= closure_angle_deg))
    return fail("near-miss bounds must be at least the closure bounds");
  if (!(wormhole_geodesic_m > 0) || !finite(wormhole_geodesic_m))
    return fail("wormhole_geodesic_m must be positive and finite");
  if (distortion_sources < 0 || distortion_pairs_per_source < 0 || worst_listed < 0)
    return fail("counts must be ≥ 0");
  return true;
}

Distribution Describe(const std::vector<double>& values) {
  Distribution d;
  d.count = static_cast<std::int64_t>(values.size());
  if (values.empty()) return d;
  std::vector<double> v = values;
  std::sort(v.begin(), v.end());
  d.min = v.front();
  d.max = v.back();
  d.p10 = Quantile(v, 0.1);
  d.median = Quantile(v, 0.5);
  d.p90 = Quantile(v, 0.9);
  double s = 0;
  for (double x : v) s += x;
  d.mean = s / v.size();
  return d;
}

std::vector<std::int32_t> StrongComponents(const ConnectivityGraph& graph, std::int32_t* count) {
  const std::int32_t n = graph.num_nodes();
  std::vector<std::int32_t> index(n, -1), low(n, 0), label(n, -1), stack;
  std::vector<char> on_stack(n, 0);
  std::vector<std::pair<std::int32_t, std::int64_t>> call;  // (node, next out-edge)
  std::int32_t next_index = 0, components = 0;
  const auto& off = graph.offsets();
  const auto& tgt = graph.targets();
  for (std::int32_t root = 0; root < n; ++root) {
    if (index[root] >= 0) continue;
    call.push_back({root, off[root]});
    index[root] = low[root] = next_index++;
    stack.push_back(root);
    on_stack[root] = 1;
    while (!call.empty()) {
      auto& [u, k] = call.back();
      if (k < off[u + 1]) {
        const std::int32_t v = tgt[k++];
        if (index[v] < 0) {
          index[v] = low[v] = next_index++;
          stack.push_back(v);
          on_stack[v] = 1;
          call.push_back({v, off[v]});
        } else if (on_stack[v]) {
          low[u] = std::min(low[u], index[v]);
        }
        continue;
      }
      const std::int32_t done = u;
      if (low[done] == index[done]) {
        std::int32_t w;
        do {
          w = stack.back();
          stack.pop_back();
          on_stack[w] = 0;
          label[w] = components;
        } while (w != done);
        ++components;
      }
      call.pop_back();
      if (!call.empty()) low[call.back().first] = std::min(low[call.back().first], low[done]);
    }
  }
  if (count) *count = components;
  return label;
}

std::string GraphAudit::BriefReport() const {
  std::ostringstream s;
  s.precision(4);
  s << "graph audit: " << num_nodes << " nodes, " << num_edges << " edges (";
  for (int c = 0; c < kNumEdgeClasses; ++c)
    s << (c ? ", " : "") << class_counts[c] << " " << EdgeClassName(static_cast<EdgeClass>(c));
  s << "); loop closures precision " << precision << ", recall " << recall << ", F1 " << f1 << "; "
    << weak_components << " weak / " << strong_components << " strong components; shortest-path Spearman "
    << spearman << " over " << distortion_pairs << " pairs";
  return s.str();
}

GraphAudit AuditGraph(const ConnectivityGraph& graph, const NodeTruth& truth,
                      const GeodesicFunction& geodesic, const GraphAuditOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("audit options", "", why);
  const std::int32_t n = graph.num_nodes();
  if (n == 0) throw InputError("graph", "", "the graph is empty");
  if (static_cast<std::int64_t>(truth.poses.size()) != n || static_cast<std::int64_t>(truth.env.size()) != n)
    throw InputError("graph", "nodes",
                     "the graph has " + std::to_string(n) + " nodes but the ground truth covers " +
                         std::to_string(truth.poses.size()) +
                         " frames: graph and dataset do not belong together");
  for (std::int32_t i = 0; i < n; ++i)
    if (!std::isfinite(truth.poses[i].x) || !std::isfinite(truth.poses[i].y) ||
        !std::isfinite(truth.poses[i].theta))
      throw InputError("ground truth", "pose " + std::to_string(i), "NaN or Inf");
  const double max_d = options.closure_distance_m + options.tolerance_m;
  const double max_a = options.closure_angle_deg + options.tolerance_deg;
  GraphAudit out;
  out.num_nodes = n;
  out.num_edges = graph.num_edges();
  out.geodesic_from_map = static_cast<bool>(geodesic);
  constexpr double kNoBound = std::numeric_limits<double>::infinity();
  // Distance from u to v; the field is built from v, so loops should keep v fixed.
  auto true_distance = [&](std::int32_t u, std::int32_t v, double bound) {
    if (truth.env[u] != truth.env[v]) return std::numeric_limits<double>::infinity();
    const Point2 a = truth.poses[u].position(), b = truth.poses[v].position();
    return geodesic ? geodesic(truth.env[u], a, b, bound) : Distance(a, b);
  };

  // Classify every edge.
  std::vector<std::vector<double>> weights(kNumEdgeClasses);
  std::unordered_set<std::uint64_t> chain_pairs;
  std::int64_t closures = 0, non_chain = 0;
  for (const auto& e : graph.Edges()) {
    AuditedEdge a;
    a.source = e.source;
    a.target = e.target;
    a.weight = e.weight;
    a.action = e.action;
    const Pose2 &p = truth.poses[e.source], &q = truth.poses[e.target];
    const bool same_env = truth.env[e.source] == truth.env[e.target];
    a.distance_m = same_env ? Distance(p.position(), q.position()) : std::numeric_limits<double>::infinity();
    a.angle_deg = AngleDeg(p, q);
    if (e.chain) {
      a.cls = EdgeClass::kChain;
      chain_pairs.insert(PairKey(e.source, e.target));
    } else {
      ++non_chain;
      if (a.distance_m <= max_d && a.angle_deg <= max_a) {
        a.cls = EdgeClass::kClosure;
        ++closures;
      } else if (a.distance_m <= options.near_miss_distance_m && a.angle_deg <= options.near_miss_angle_deg) {
        a.cls = EdgeClass::kNearMiss;
      } else {
        // Farther than the threshold in a straight line: a wormhole whatever the walls. Else
        // only a geodesic bounded just above the threshold is needed to decide.
        a.geodesic_m = a.distance_m > options.wormhole_geodesic_m
                           ? a.distance_m
                           : true_distance(e.source, e.target, 1.01 * options.wormhole_geodesic_m);
        a.cls = a.geodesic_m > options.wormhole_geodesic_m ? EdgeClass::kWormhole : EdgeClass::kSpurious;
      }
    }
    if (a.cls != EdgeClass::kSpurious && a.cls != EdgeClass::kWormhole) a.geodesic_m = a.distance_m;
    ++out.class_counts[static_cast<int>(a.cls)];
    weights[static_cast<int>(a.cls)].push_back(a.weight);
    out.edges.push_back(a);
  }
  for (int c = 0; c < kNumEdgeClasses; ++c) out.weight_by_class[c] = Describe(weights[c]);

  // Ground-truth connectivity: ordered pairs within tolerance, not already chain edges.
  std::int32_t num_envs = 0;
  for (auto e : truth.env) num_envs = std::max(num_envs, e + 1);
  for (std::int32_t env = 0; env < num_envs; ++env) {
    std::vector<std::int32_t> ids;
    for (std::int32_t i = 0; i < n; ++i)
      if (truth.env[i] == env) ids.push_back(i);
    if (ids.empty()) continue;
    PositionCloud cloud{truth.poses, ids};
    PositionTree tree(2, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
    tree.buildIndex();
    std::vector<std::pair<std::uint32_t, double>> found;
    for (std::int32_t u : ids) {
      const double q[2] = {truth.poses[u].x, truth.poses[u].y};
      found.clear();
      tree.radiusSearch(q, max_d * max_d, found, nanoflann::SearchParams(32, 0.0, false));
      for (const auto& f : found) {
        const std::int32_t v = ids[f.first];
        if (v == u || AngleDeg(truth.poses[u], truth.poses[v]) > max_a) continue;
        if (!chain_pairs.count(PairKey(u, v))) ++out.true_pairs;
      }
    }
  }
  out.precision = non_chain > 0 ? static_cast<double>(closures) / non_chain : 0.0;
  out.recall = out.true_pairs > 0 ? static_cast<double>(closures) / out.true_pairs : 0.0;
  out.f1 =
      out.precision + out.recall > 0 ? 2 * out.precision * out.recall / (out.precision + out.recall) : 0.0;

  // Structure.
  graph.WeakComponents(&out.weak_components);
  const auto strong = StrongComponents(graph, &out.strong_components);
  {
    std::vector<std::int32_t> size(static_cast<std::size_t>(out.strong_components), 0);
    for (auto l : strong) ++size[l];
    out.largest_strong = size.empty() ? 0 : *std::max_element(size.begin(), size.end());
  }
  std::vector<double> out_deg(n, 0), in_deg(n, 0);
  for (std::int32_t u = 0; u < n; ++u) {
    for (std::int64_t k = graph.offsets()[u]; k < graph.offsets()[u + 1]; ++k) {
      if (graph.targets()[k] == u) continue;
      out_deg[u] += 1;
      in_deg[graph.targets()[k]] += 1;
    }
  }
  for (std::int32_t u = 0; u < n; ++u) out.isolated_nodes += (out_deg[u] == 0 && in_deg[u] == 0);
  out.out_degree = Describe(out_deg);
  out.in_degree = Describe(in_deg);

  // Shortest-path distortion: d_G from sampled sources against the true distance, for the
  // graph and for the graph without its spurious and wormhole edges (the same sampled pairs):
  // the difference is what the false edges cost.
  auto sample_distortion = [&](const ConnectivityGraph& g, std::int64_t* unreachable) {
    Rng rng(options.seed);
    const auto pick = [&] {
      return static_cast<std::int32_t>(rng.UniformInt(static_cast<std::uint64_t>(n)));
    };
    std::vector<DistortionPair> pairs;
    for (int s = 0; s < options.distortion_sources; ++s) {
      const std::int32_t src = pick();
      const std::vector<float> dist = g.Dijkstra(src);
      for (int p = 0; p < options.distortion_pairs_per_source; ++p) {
        const std::int32_t dst = pick();
        if (dst == src || truth.env[dst] != truth.env[src]) continue;
        if (!std::isfinite(dist[dst])) {
          ++*unreachable;
          continue;
        }
        const double t = true_distance(dst, src, kNoBound);  // the field from src serves every dst
        if (!std::isfinite(t)) continue;
        pairs.push_back({src, dst, dist[dst], t, 0.0});
      }
    }
    return pairs;
  };
  auto columns = [](const std::vector<DistortionPair>& pairs, std::vector<double>* t,
                    std::vector<double>* g) {
    for (const auto& p : pairs) {
      t->push_back(p.true_distance);
      g->push_back(p.graph_distance);
    }
  };
  out.distortion_sample = sample_distortion(graph, &out.unreachable_pairs);
  out.distortion_pairs = static_cast<std::int64_t>(out.distortion_sample.size());
  if (out.distortion_sample.size() >= 3) {
    std::vector<double> t, g;
    columns(out.distortion_sample, &t, &g);
    out.spearman = SpearmanRho(g, t);
    const AffineFit fit = FitAffine(t, g);
    out.fit_slope = fit.slope;
    out.fit_intercept = fit.intercept;
    out.fit_rms = fit.rms_residual;
    for (auto& p : out.distortion_sample)
      p.residual = p.graph_distance - (fit.slope * p.true_distance + fit.intercept);
    std::vector<DistortionPair> pairs = out.distortion_sample;
    std::sort(pairs.begin(), pairs.end(), [](const DistortionPair& a, const DistortionPair& b) {
      return std::abs(a.residual) > std::abs(b.residual);
    });
    pairs.resize(std::min<std::size_t>(pairs.size(), static_cast<std::size_t>(options.worst_listed)));
    out.worst_pairs = pairs;
  }
  {
    std::vector<GraphEdge> kept;
    const auto all = graph.Edges();
    for (size_t k = 0; k < all.size(); ++k)
      if (out.edges[k].cls != EdgeClass::kSpurious && out.edges[k].cls != EdgeClass::kWormhole)
        kept.push_back(all[k]);
    std::int64_t unreachable = 0;
    const auto clean = sample_distortion(ConnectivityGraph(n, std::move(kept)), &unreachable);
    if (clean.size() >= 3) {
      std::vector<double> t, g;
      columns(clean, &t, &g);
      out.spearman_without_false_edges = SpearmanRho(g, t);
    }
  }

  // The worst edges: wormholes, then other spurious edges, farthest first (straight-line
  // distance orders them; the listed ones then get their exact geodesic).
  for (const auto& e : out.edges)
    if (e.cls == EdgeClass::kWormhole || e.cls == EdgeClass::kSpurious) out.worst_edges.push_back(e);
  std::sort(out.worst_edges.begin(), out.worst_edges.end(), [](const AuditedEdge& a, const AuditedEdge& b) {
    if ((a.cls == EdgeClass::kWormhole) != (b.cls == EdgeClass::kWormhole))
      return a.cls == EdgeClass::kWormhole;
    return a.distance_m > b.distance_m;
  });
  out.worst_edges.resize(
      std::min<std::size_t>(out.worst_edges.size(), static_cast<std::size_t>(options.worst_listed)));
  for (auto& e : out.worst_edges)
    if (std::isfinite(e.distance_m)) e.geodesic_m = true_distance(e.source, e.target, kNoBound);
  return out;
}

}  // namespace o4a::analysis
