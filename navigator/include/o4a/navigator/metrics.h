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
  double cft = 0;  // 1 when no step collided
  // How the episode ended, for the diagnosis: success and these four sum to 1.
  double stop_near = 0;             // STOP within twice the success distance: a near miss of the stop rule
  double stop_far = 0;              // STOP further from the goal: a look-alike of the goal view
  double missed_stop = 0;           // out of steps after passing within the success distance
  double lost = 0;                  // out of steps, never within it: thrashing, walled in or wandering
  double turn_share = 0;            // LEFT and RIGHT among the decisions
  double forward_masked_share = 0;  // FORWARD masked by the scan among the scored decisions (NaN: none)
};

struct EpisodeOutcome {
  double start_geodesic = 0;  // d0
  double path_length = 0;     // metres actually travelled
  double final_geodesic = 0;  // at the end of the episode
  double min_geodesic = 0;    // over every visited pose
  bool stopped = false;       // the agent called STOP (vs ran out of steps)
  int collisions = 0;
  int decisions = 0;         // actions taken, the final STOP included
  int turns = 0;             // of them LEFT or RIGHT
  int scored_decisions = 0;  // decisions that scored candidates (the potential methods)
  int forward_masked = 0;    // of them with FORWARD masked by the collision checker
};

EpisodeMetrics ComputeMetrics(const EpisodeOutcome& outcome, double success_distance = 1.0);

struct MetricSummary {  // each rate with its 95 % confidence half-width
  int episodes = 0;
  MeanCi sr, ssr, spl, soft_spl, dtg, collisions, cft;
  MeanCi stop_near, stop_far, missed_stop, lost, turn_share;
  MeanCi forward_masked_share;  // over the episodes that scored candidates (NaN: none did)
};
MetricSummary Summarise(const std::vector<EpisodeMetrics>& episodes);

// Every summarised metric: its name in navigation_report.json, its per-episode value and its summary.
struct MetricColumn {
  const char* name;
  double EpisodeMetrics::*episode;
  MeanCi MetricSummary::*summary;
};
extern const std::vector<MetricColumn> kMetricColumns;

}  // namespace o4a::nav
