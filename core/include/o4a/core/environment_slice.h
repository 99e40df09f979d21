#pragma once
// One environment cut out of files that hold several: datasets, embeddings and graphs number
// their frames in file order across environments (docs/FORMATS.md), and each environment is a
// contiguous range of that numbering. Graph methods, p+ training and the reports work on one
// environment at a time, renumbered from 0.
#include <cstdint>
#include <string>
#include <vector>

#include "o4a/core/connectivity_graph.h"
#include "o4a/core/dataset.h"
#include "o4a/core/embeddings_file.h"

namespace o4a {

// The nodes [begin, end) of one environment in the numbering across environments.
struct NodeRange {
  std::int64_t begin = 0;
  std::int64_t end = 0;
  std::int64_t size() const { return end - begin; }
  bool Contains(std::int64_t node) const { return node >= begin && node < end; }
};

// The rows of environment `env` (an index into env_names).
NodeRange EnvironmentRange(const Embeddings& embeddings, std::size_t env);
// The rows of the environment named `env`; InputError naming `source` (the embeddings' file)
// when there is none.
NodeRange EnvironmentRange(const Embeddings& embeddings, const std::string& env, const std::string& source);
// The frames of environment `env` of a dataset.
NodeRange EnvironmentRange(const DatasetReader& data, int env);

// The edges with both ends in `range`, renumbered so that range.begin is node 0, in the
// graph's order; a graph of range.size() nodes.
ConnectivityGraph SliceGraph(const ConnectivityGraph& graph, NodeRange range);
// The embeddings of `range`, row after row (range.size() × dim values).
std::vector<float> SliceRows(const Embeddings& embeddings, NodeRange range);

}  // namespace o4a
