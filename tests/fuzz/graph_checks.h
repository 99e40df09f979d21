#pragma once
// What the audits and the navigator do with a graph they read: its edges, components and shortest
// paths. A graph a reader accepted must survive all of it.
#include "o4a/core/connectivity_graph.h"

namespace o4a::fuzz {

inline void UseGraph(const ConnectivityGraph& g) {
  if (g.num_nodes() > (1 << 16)) return;  // a large declared node count is valid but slow to walk
  std::int32_t components = 0;
  g.WeakComponents(&components);
  g.Edges();
  const auto to = g.Reversed().Dijkstra(0);
  for (std::int32_t u = 0; u < g.num_nodes(); ++u) g.NextEdgeTowards(to, u);
  g.WithMotionClosuresWeighed(2.0).Dijkstra(g.num_nodes() - 1);
}

}  // namespace o4a::fuzz
