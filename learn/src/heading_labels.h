#pragma once
// Heading-aware labels for p+ (o4a's addition; docs/LEARNING.md, "Heading-aware geodesic
// labels"). d_G at one frame's resolution hardly tells which way to turn: two frames side by
// side in place and heading are equally near the goal. A label then also counts the turns that
// face the way the shortest path leaves a frame: the point of its graph path `lookahead_m` on,
// placed by composing the motions of the path's edge actions (recorded on the chain, f†'s on a
// closure) — the robot's own action sizes, no pose.
#include <cstdint>
#include <vector>

#include "dead_reckoning.h"
#include "o4a/core/connectivity_graph.h"

namespace o4a::learn {

struct HeadingLabelOptions {
  double turn_cost = 0.0;    // added per rotation step of the turn (in d_G's units); 0: plain d_G
  double lookahead_m = 0.5;  // how far along the path the point to face lies
  int max_hops = 64;         // a path that gets no further from the frame in this many edges: no turn
  StepSizes steps;
};

// `to_goal[u]` = d_G(u, goal) for every node (Dijkstra on the reversed graph); `g` the graph.
// Adds to every finite entry the turns that face u's path to the goal.
void AddTurnsTowardsGoal(const ConnectivityGraph& g, const HeadingLabelOptions& o,
                         std::vector<float>* to_goal);

// `from_source[t]` = d_G(source, t) for every node (Dijkstra on `g`); `reversed` = g.Reversed().
// Adds to every finite entry the turns at the source that face its path to t.
void AddTurnsFromSource(const ConnectivityGraph& reversed, std::int32_t source, const HeadingLabelOptions& o,
                        std::vector<float>* from_source);

}  // namespace o4a::learn
