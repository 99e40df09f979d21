#include "o4a/core/environment_slice.h"

#include <algorithm>

#include "o4a/core/errors.h"

namespace o4a {

NodeRange EnvironmentRange(const Embeddings& embeddings, std::size_t env) {
  O4A_CHECK(env + 1 < embeddings.env_offsets.size(), "environment index out of range");
  return {embeddings.env_offsets[env], embeddings.env_offsets[env + 1]};
}

NodeRange EnvironmentRange(const Embeddings& embeddings, const std::string& env, const std::string& source) {
  const auto& names = embeddings.env_names;
  const auto it = std::find(names.begin(), names.end(), env);
  if (it == names.end()) throw InputError(source, "env", "has no environment '" + env + "'");
  return EnvironmentRange(embeddings, static_cast<std::size_t>(it - names.begin()));
}

NodeRange EnvironmentRange(const DatasetReader& data, int env) {
  const std::int64_t first = data.GlobalOffset(env);
  return {first, first + data.NumFrames(env)};
}

ConnectivityGraph SliceGraph(const ConnectivityGraph& graph, NodeRange range) {
  O4A_CHECK(range.begin >= 0 && range.begin <= range.end && range.end <= graph.num_nodes(),
            "node range outside the graph");
  std::vector<GraphEdge> edges;
  for (const auto& e : graph.Edges())
    if (range.Contains(e.source) && range.Contains(e.target))
      edges.push_back({static_cast<std::int32_t>(e.source - range.begin),
                       static_cast<std::int32_t>(e.target - range.begin), e.weight, e.action, e.chain});
  return ConnectivityGraph(static_cast<std::int32_t>(range.size()), std::move(edges));
}

std::vector<float> SliceRows(const Embeddings& embeddings, NodeRange range) {
  O4A_CHECK(range.begin >= 0 && range.begin <= range.end && range.end <= embeddings.num,
            "node range outside the embeddings");
  return std::vector<float>(embeddings.values.begin() + range.begin * embeddings.dim,
                            embeddings.values.begin() + range.end * embeddings.dim);
}

}  // namespace o4a
