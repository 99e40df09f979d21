#include "heading_labels.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace o4a::learn {

namespace {

// An edge's action is an Action id (STOP 0, FORWARD 1, LEFT 2, RIGHT 3; -1 unknown: no motion).
Motion EdgeMotion(std::int8_t action, const StepSizes& s) { return MotionOfClass(action + 1, s); }

// The turn, in rotation steps, that faces a point given in the frame's own coordinates.
double TurnsToFace(const Motion& m, const StepSizes& s) {
  return std::abs(std::atan2(m.y, m.x)) / s.rotate_rad;
}

bool FarEnough(const Motion& m, const HeadingLabelOptions& o) {
  return std::hypot(m.x, m.y) >= o.lookahead_m - 1e-6;
}

}  // namespace

void AddTurnsTowardsGoal(const ConnectivityGraph& g, const HeadingLabelOptions& o,
                         std::vector<float>* to_goal) {
  if (o.turn_cost <= 0) return;
  std::vector<float>& d = *to_goal;
  const std::int32_t n = g.num_nodes();
  // Every node's next edge on its shortest path to the goal.
  std::vector<std::int64_t> next(static_cast<size_t>(n), -1);
  for (std::int32_t u = 0; u < n; ++u)
    if (std::isfinite(d[u])) next[u] = g.NextEdgeTowards(d, u);
  std::vector<float> turns(static_cast<size_t>(n), 0.0f);
  for (std::int32_t u = 0; u < n; ++u) {
    Motion m;
    std::int32_t w = u;
    for (int hop = 0; hop < o.max_hops && next[w] >= 0; ++hop) {
      const std::int64_t k = next[w];
      m = m.Then(EdgeMotion(g.actions()[k], o.steps));
      w = g.targets()[k];
      if (FarEnough(m, o)) {
        turns[u] = static_cast<float>(TurnsToFace(m, o.steps));
        break;
      }
    }
  }
  for (std::int32_t u = 0; u < n; ++u)
    if (std::isfinite(d[u])) d[u] += static_cast<float>(o.turn_cost) * turns[u];
}

void AddTurnsFromSource(const ConnectivityGraph& reversed, std::int32_t source, const HeadingLabelOptions& o,
                        std::vector<float>* from_source) {
  if (o.turn_cost <= 0) return;
  std::vector<float>& d = *from_source;
  const std::int32_t n = reversed.num_nodes();
  // The shortest-path tree from the source: every node's parent edge, an in-edge (an out-edge
  // of the reversed graph).
  std::vector<std::int64_t> parent(static_cast<size_t>(n), -1);
  std::vector<std::int32_t> order;
  for (std::int32_t t = 0; t < n; ++t)
    if (std::isfinite(d[t])) {
      order.push_back(t);
      parent[t] = reversed.NextEdgeTowards(d, t);
    }
  // Down the tree in order of distance, parents first: where each node lies in the source's
  // frame, and the turn that faces the first node of its path `lookahead_m` away.
  std::stable_sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) { return d[a] < d[b]; });
  std::vector<Motion> at(static_cast<size_t>(n));
  std::vector<std::optional<float>> turns(static_cast<size_t>(n));
  for (const std::int32_t t : order) {
    const std::int64_t k = parent[t];
    if (t == source || k < 0) continue;
    const std::int32_t p = reversed.targets()[k];
    at[t] = at[p].Then(EdgeMotion(reversed.actions()[k], o.steps));
    if (turns[p])
      turns[t] = turns[p];
    else if (FarEnough(at[t], o))
      turns[t] = static_cast<float>(TurnsToFace(at[t], o.steps));
  }
  for (const std::int32_t t : order)
    if (turns[t]) d[t] += static_cast<float>(o.turn_cost) * *turns[t];
}

}  // namespace o4a::learn
