#include "o4a/analysis/neighbor_graph.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <nanoflann.hpp>
#include <queue>
#include <thread>

#include "o4a/core/errors.h"
#include "o4a/core/threads.h"

namespace o4a::analysis {
namespace {

struct TableCloud {
  const PointTable& t;
  std::size_t kdtree_get_point_count() const { return static_cast<std::size_t>(t.rows); }
  double kdtree_get_pt(std::size_t i, std::size_t d) const { return t.values[i * t.cols + d]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};
using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, TableCloud>,
                                                   TableCloud, -1, std::uint32_t>;

struct Arc {
  std::int32_t u, v;
  float w;
};

NeighborGraph FromArcs(std::int32_t n, std::vector<Arc> arcs) {
  // Both directions, then keep the lightest of each (u, v).
  const std::size_t m = arcs.size();
  arcs.reserve(2 * m);
  for (std::size_t i = 0; i < m; ++i) arcs.push_back({arcs[i].v, arcs[i].u, arcs[i].w});
  std::sort(arcs.begin(), arcs.end(), [](const Arc& a, const Arc& b) {
    return a.u != b.u ? a.u < b.u : (a.v != b.v ? a.v < b.v : a.w < b.w);
  });
  NeighborGraph g;
  g.num_nodes = n;
  g.offsets.assign(static_cast<std::size_t>(n) + 1, 0);
  for (std::size_t i = 0; i < arcs.size(); ++i) {
    if (arcs[i].u == arcs[i].v) continue;
    if (i > 0 && arcs[i - 1].u == arcs[i].u && arcs[i - 1].v == arcs[i].v) continue;
    g.targets.push_back(arcs[i].v);
    g.weights.push_back(arcs[i].w);
    ++g.offsets[arcs[i].u + 1];
  }
  for (std::int32_t u = 0; u < n; ++u) g.offsets[u + 1] += g.offsets[u];
  return g;
}

}  // namespace

std::vector<std::int32_t> NeighborGraph::Components(std::int32_t* count) const {
  std::vector<std::int32_t> label(static_cast<std::size_t>(num_nodes), -1);
  std::int32_t c = 0;
  std::vector<std::int32_t> stack;
  for (std::int32_t s = 0; s < num_nodes; ++s) {
    if (label[s] >= 0) continue;
    label[s] = c;
    stack.push_back(s);
    while (!stack.empty()) {
      const std::int32_t u = stack.back();
      stack.pop_back();
      for (std::int64_t k = offsets[u]; k < offsets[u + 1]; ++k)
        if (label[targets[k]] < 0) {
          label[targets[k]] = c;
          stack.push_back(targets[k]);
        }
    }
    ++c;
  }
  if (count) *count = c;
  return label;
}

NeighborGraph NeighborGraph::Induced(const std::vector<std::int32_t>& nodes) const {
  std::vector<std::int32_t> index(static_cast<std::size_t>(num_nodes), -1);
  for (std::size_t i = 0; i < nodes.size(); ++i) index[nodes[i]] = static_cast<std::int32_t>(i);
  NeighborGraph g;
  g.num_nodes = static_cast<std::int32_t>(nodes.size());
  g.offsets.assign(nodes.size() + 1, 0);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const std::int32_t u = nodes[i];
    for (std::int64_t k = offsets[u]; k < offsets[u + 1]; ++k)
      if (index[targets[k]] >= 0) {
        g.targets.push_back(index[targets[k]]);
        g.weights.push_back(weights[k]);
      }
    g.offsets[i + 1] = static_cast<std::int64_t>(g.targets.size());
  }
  return g;
}

NeighborGraph BuildKnnGraph(const PointTable& points, int k) {
  O4A_CHECK(k >= 1, "k must be positive");
  const std::int32_t n = static_cast<std::int32_t>(points.rows);
  if (n <= k)
    throw InputError("points", "k",
                     "k = " + std::to_string(k) + " needs more than k points, got " + std::to_string(n));
  TableCloud cloud{points};
  KdTree tree(points.cols, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  tree.buildIndex();
  std::vector<Arc> arcs(static_cast<std::size_t>(n) * k);
  const int threads = ThreadsOrAllCores(0);
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      std::vector<std::uint32_t> idx(k + 1);
      std::vector<double> d2(k + 1);
      for (std::int32_t i = t; i < n; i += threads) {
        const std::size_t found = tree.knnSearch(points.row(i), k + 1, idx.data(), d2.data());
        int written = 0;
        for (std::size_t j = 0; j < found && written < k; ++j) {
          if (static_cast<std::int32_t>(idx[j]) == i) continue;  // the point itself
          arcs[static_cast<std::size_t>(i) * k + written++] = {i, static_cast<std::int32_t>(idx[j]),
                                                               static_cast<float>(std::sqrt(d2[j]))};
        }
        // A duplicate of i may have displaced i itself from the k + 1; pad with the last.
        for (; written < k; ++written)
          arcs[static_cast<std::size_t>(i) * k + written] =
              arcs[static_cast<std::size_t>(i) * k + written - 1];
      }
    });
  for (auto& th : pool) th.join();
  return FromArcs(n, std::move(arcs));
}

NeighborGraph Undirected(const ConnectivityGraph& graph) {
  std::vector<Arc> arcs;
  arcs.reserve(static_cast<std::size_t>(graph.num_edges()));
  for (std::int32_t u = 0; u < graph.num_nodes(); ++u)
    for (std::int64_t k = graph.offsets()[u]; k < graph.offsets()[u + 1]; ++k)
      arcs.push_back({u, graph.targets()[k], graph.weights()[k]});
  return FromArcs(graph.num_nodes(), std::move(arcs));
}

std::vector<float> ShortestPathRows(const NeighborGraph& graph, const std::vector<std::int32_t>& sources,
                                    int threads, const ProgressCallback& progress) {
  const std::size_t n = static_cast<std::size_t>(graph.num_nodes);
  std::vector<float> rows(sources.size() * n, std::numeric_limits<float>::infinity());
  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> cancelled{false};
  std::mutex progress_mutex;
  auto worker = [&] {
    using Entry = std::pair<float, std::int32_t>;
    std::vector<Entry> heap;
    for (std::size_t s; (s = next++) < sources.size() && !cancelled;) {
      float* dist = rows.data() + s * n;
      heap.clear();
      dist[sources[s]] = 0.0f;
      heap.push_back({0.0f, sources[s]});
      while (!heap.empty()) {
        std::pop_heap(heap.begin(), heap.end(), std::greater<Entry>());
        const auto [d, u] = heap.back();
        heap.pop_back();
        if (d > dist[u]) continue;
        for (std::int64_t k = graph.offsets[u]; k < graph.offsets[u + 1]; ++k) {
          const float nd = d + graph.weights[k];
          const std::int32_t v = graph.targets[k];
          if (nd < dist[v]) {
            dist[v] = nd;
            heap.push_back({nd, v});
            std::push_heap(heap.begin(), heap.end(), std::greater<Entry>());
          }
        }
      }
      const std::size_t d = ++done;
      if (progress && (d % 64 == 0 || d == sources.size())) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        if (!progress(static_cast<std::int64_t>(d), static_cast<std::int64_t>(sources.size()), ""))
          cancelled = true;
      }
    }
  };
  const int count = ThreadsOrAllCores(threads);
  std::vector<std::thread> pool;
  for (int t = 0; t < count; ++t) pool.emplace_back(worker);
  for (auto& th : pool) th.join();
  if (cancelled) throw InputError("shortest paths", "", "cancelled");
  return rows;
}

}  // namespace o4a::analysis
