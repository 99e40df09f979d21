#pragma once
// Navigation metrics exactly as habitat-lab defines them (success within 1 m on STOP, SPL,
// soft-SPL, distance to goal) plus SSR, collisions and collision-free trajectories, per
// episode and aggregated per difficulty bin with 95 % confidence intervals.
#include <map>
#include <string>
#include <vector>

#include "o4a/core/statistics.h"

namespace o4a::nav {

struct EpisodeMetrics {
  double success = 0;   // 1 when the agent called STOP within success_distance of the goal (geodesic)
  double ssr = 0;       // 1 when it was within success_distance at any step
  double spl = 0;       // success · d0 / max(d0, path length)
  double soft_spl = 0;  // max(0, 1 − dtg / d0) · d0 / max(d0, path length)
  double dtg = 0;       // final geodesic distance to the goal
  double collisions = 0;
  double cft = 0;       // 1 when no step collided
};

struct EpisodeOutcome {
  double start_geodesic = 0;   // d0
  double path_length = 0;      // metres actually travelled
  double final_geodesic = 0;   // at the end of the episode
  double min_geodesic = 0;     // over every visited pose
  bool stopped = false;        // the agent called STOP (vs ran out of steps)
  int collisions = 0;
};

EpisodeMetrics ComputeMetrics(const EpisodeOutcome& outcome, double success_distance = 1.0);

struct MetricSummary {  // each rate with its 95 % confidence half-width
  int episodes = 0;
  MeanCi sr, ssr, spl, soft_spl, dtg, collisions, cft;
};
MetricSummary Summarise(const std::vector<EpisodeMetrics>& episodes);

}  // namespace o4a::nav
