#include "o4a/core/connectivity_graph.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <queue>
#include <sstream>

#include "o4a/core/atomic_write.h"
#include "o4a/core/errors.h"
#include "o4a/core/hdf5_file.h"
#include "o4a/core/pose.h"

namespace o4a {

ConnectivityGraph::ConnectivityGraph(std::int32_t num_nodes, std::vector<GraphEdge> edges)
    : num_nodes_(num_nodes) {
  for (const auto& e : edges)
    O4A_CHECK(e.source >= 0 && e.source < num_nodes && e.target >= 0 && e.target < num_nodes,
              "edge endpoint out of range");
  std::stable_sort(edges.begin(), edges.end(), [](const GraphEdge& a, const GraphEdge& b) {
    if (a.source != b.source) return a.source < b.source;
    if (a.target != b.target) return a.target < b.target;
    return a.chain > b.chain;  // the chain edge first, so it survives deduplication
  });
  offsets_.assign(static_cast<size_t>(num_nodes) + 1, 0);
  for (size_t i = 0; i < edges.size(); ++i) {
    const auto& e = edges[i];
    if (i > 0 && edges[i - 1].source == e.source && edges[i - 1].target == e.target) continue;
    targets_.push_back(e.target);
    weights_.push_back(e.weight);
    actions_.push_back(e.action);
    chain_.push_back(e.chain ? 1 : 0);
    ++offsets_[e.source + 1];
  }
  for (std::int32_t u = 0; u < num_nodes; ++u) offsets_[u + 1] += offsets_[u];
}

std::int64_t ConnectivityGraph::num_chain_edges() const {
  std::int64_t n = 0;
  for (auto c : chain_) n += c;
  return n;
}

std::vector<GraphEdge> ConnectivityGraph::Edges() const {
  std::vector<GraphEdge> out;
  out.reserve(targets_.size());
  for (std::int32_t u = 0; u < num_nodes_; ++u)
    for (std::int64_t k = offsets_[u]; k < offsets_[u + 1]; ++k)
      out.push_back({u, targets_[k], weights_[k], actions_[k], chain_[k] != 0});
  return out;
}

ConnectivityGraph ConnectivityGraph::Reversed(bool unit_weights) const {
  std::vector<GraphEdge> edges = Edges();
  for (auto& e : edges) {
    std::swap(e.source, e.target);
    if (unit_weights) e.weight = 1.0f;
  }
  return ConnectivityGraph(num_nodes_, std::move(edges));
}

ConnectivityGraph ConnectivityGraph::WithMotionClosuresWeighed(double factor) const {
  std::vector<GraphEdge> edges = Edges();
  for (auto& e : edges)
    if (!e.chain && e.action != static_cast<std::int8_t>(Action::kStop))
      e.weight *= static_cast<float>(factor);
  return ConnectivityGraph(num_nodes_, std::move(edges));
}

std::vector<float> ConnectivityGraph::Dijkstra(std::int32_t source) const {
  O4A_CHECK(source >= 0 && source < num_nodes_, "Dijkstra source out of range");
  std::vector<float> dist(static_cast<size_t>(num_nodes_), kGraphUnreachable);
  using Entry = std::pair<float, std::int32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  dist[source] = 0.0f;
  queue.push({0.0f, source});
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (d > dist[u]) continue;
    for (std::int64_t k = offsets_[u]; k < offsets_[u + 1]; ++k) {
      const float nd = d + weights_[k];
      if (nd < dist[targets_[k]]) {
        dist[targets_[k]] = nd;
        queue.push({nd, targets_[k]});
      }
    }
  }
  return dist;
}

std::int64_t ConnectivityGraph::NextEdgeTowards(const std::vector<float>& to, std::int32_t u,
                                                bool unit_weights) const {
  O4A_CHECK(static_cast<std::int32_t>(to.size()) == num_nodes_ && u >= 0 && u < num_nodes_,
            "NextEdgeTowards: bad node");
  std::int64_t best_edge = -1;
  double best = std::numeric_limits<double>::infinity();
  for (std::int64_t k = offsets_[u]; k < offsets_[u + 1]; ++k) {
    const std::int32_t v = targets_[k];
    if (!(to[v] < to[u])) continue;
    const double c = (unit_weights ? 1.0 : weights_[k]) + to[v];
    if (c < best) best = c, best_edge = k;
  }
  return best_edge;
}

std::vector<std::int32_t> ConnectivityGraph::WeakComponents(std::int32_t* count) const {
  std::vector<std::int32_t> parent(static_cast<size_t>(num_nodes_));
  for (std::int32_t i = 0; i < num_nodes_; ++i) parent[i] = i;
  auto find = [&](std::int32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (std::int32_t u = 0; u < num_nodes_; ++u)
    for (std::int64_t k = offsets_[u]; k < offsets_[u + 1]; ++k) {
      const std::int32_t a = find(u), b = find(targets_[k]);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  std::vector<std::int32_t> label(static_cast<size_t>(num_nodes_), -1),
      root_label(static_cast<size_t>(num_nodes_), -1);
  std::int32_t n = 0;
  for (std::int32_t u = 0; u < num_nodes_; ++u) {
    const std::int32_t r = find(u);
    if (root_label[r] < 0) root_label[r] = n++;
    label[u] = root_label[r];
  }
  if (count) *count = n;
  return label;
}

namespace {
constexpr const char* kGraphFormat = "o4a.graph";
constexpr std::int64_t kGraphVersion = 1;
// num_nodes is one number in the header while the CSR arrays take bytes per node: above this a
// header would make a few bytes of file cost gigabytes. 67 million frames is far beyond any dataset.
constexpr std::int64_t kMaxGraphNodes = std::int64_t{1} << 26;
}  // namespace

void WriteGraphH5(const ConnectivityGraph& graph, const std::string& path, const std::string& config_yaml) {
  WriteH5Atomically(path, [&](H5File& f) {
    f.WriteAttribute("/", "format", std::string(kGraphFormat));
    f.WriteAttribute("/", "format_version", kGraphVersion);
    f.WriteAttribute("/", "config", config_yaml);
    f.WriteAttribute("/", "num_nodes", static_cast<std::int64_t>(graph.num_nodes()));
    const auto edges = graph.Edges();
    const std::int64_t m = static_cast<std::int64_t>(edges.size());
    std::vector<std::int32_t> st(static_cast<size_t>(2 * m));
    std::vector<float> w(static_cast<size_t>(m));
    std::vector<std::int8_t> a(static_cast<size_t>(m)), c(static_cast<size_t>(m));
    for (std::int64_t i = 0; i < m; ++i) {
      st[2 * i] = edges[i].source;
      st[2 * i + 1] = edges[i].target;
      w[i] = edges[i].weight;
      a[i] = edges[i].action;
      c[i] = edges[i].chain ? 1 : 0;
    }
    f.Write<std::int32_t>("/edges", {m, 2}, st);
    f.Write<float>("/weight", {m}, w);
    f.Write<std::int8_t>("/action", {m}, a);
    f.Write<std::int8_t>("/chain", {m}, c);
  });
}

ConnectivityGraph ReadGraphH5(const std::string& path) {
  const H5File f = H5File::OpenRead(path);
  if (!f.HasAttribute("/", "format") || f.ReadStringAttribute("/", "format") != kGraphFormat)
    throw InputError(path, "/@format", "not an o4a graph file");
  if (f.ReadIntAttribute("/", "format_version") != kGraphVersion)
    throw InputError(path, "/@format_version", "unsupported graph version");
  const std::int64_t n = f.ReadIntAttribute("/", "num_nodes");
  if (n <= 0 || n > kMaxGraphNodes)
    throw InputError(path, "/@num_nodes", "must be positive and at most 2^26 (" + std::to_string(n) + ")");
  std::vector<std::int64_t> dims;
  const auto st = f.Read<std::int32_t>("/edges", &dims);
  if (dims.size() != 2 || dims[1] != 2) throw InputError(path, "/edges", "expected shape [M,2]");
  const std::int64_t m = dims[0];
  const auto w = f.Read<float>("/weight", &dims);
  if (dims != std::vector<std::int64_t>{m}) throw InputError(path, "/weight", "expected shape [M]");
  const auto a = f.Read<std::int8_t>("/action", &dims);
  if (dims != std::vector<std::int64_t>{m}) throw InputError(path, "/action", "expected shape [M]");
  const auto c = f.Read<std::int8_t>("/chain", &dims);
  if (dims != std::vector<std::int64_t>{m}) throw InputError(path, "/chain", "expected shape [M]");
  std::vector<GraphEdge> edges(static_cast<size_t>(m));
  for (std::int64_t i = 0; i < m; ++i) {
    const std::int32_t s = st[2 * i], t = st[2 * i + 1];
    if (s < 0 || s >= n || t < 0 || t >= n)
      throw InputError(path, "/edges", "edge " + std::to_string(i) + " names an unknown node id");
    if (!std::isfinite(w[i]) || w[i] < 0)
      throw InputError(path, "/weight", "edge " + std::to_string(i) + " has a negative or non-finite weight");
    edges[i] = {s, t, w[i], a[i], c[i] != 0};
  }
  return ConnectivityGraph(static_cast<std::int32_t>(n), std::move(edges));
}

void WriteGraphML(const ConnectivityGraph& graph, const std::string& path) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<graphml xmlns=\"http://graphml.graphdrawing.org/xmlns\">\n"
      << "  <key id=\"frame\" for=\"node\" attr.name=\"frame\" attr.type=\"long\"/>\n"
      << "  <key id=\"weight\" for=\"edge\" attr.name=\"weight\" attr.type=\"double\"/>\n"
      << "  <key id=\"action\" for=\"edge\" attr.name=\"action\" attr.type=\"int\"/>\n"
      << "  <key id=\"chain\" for=\"edge\" attr.name=\"chain\" attr.type=\"boolean\"/>\n"
      << "  <graph id=\"G\" edgedefault=\"directed\">\n";
  for (std::int32_t u = 0; u < graph.num_nodes(); ++u)
    out << "    <node id=\"n" << u << "\"><data key=\"frame\">" << u << "</data></node>\n";
  for (const auto& e : graph.Edges())
    out << "    <edge source=\"n" << e.source << "\" target=\"n" << e.target << "\"><data key=\"weight\">"
        << e.weight << "</data><data key=\"action\">" << int(e.action) << "</data><data key=\"chain\">"
        << (e.chain ? "true" : "false") << "</data></edge>\n";
  out << "  </graph>\n</graphml>\n";
  WriteFileAtomically(path, out.str());
}

}  // namespace o4a
