#pragma once
// Data collection: trajectories that wander between random nearby waypoints along
// shortest paths, with random actions mixed in (globally sub-optimal, as in the paper),
// optionally seeking the walls, turning on the spot to cover every heading, and seeking the
// places the collection has covered least.
#include <cstdint>
#include <string>

#include "o4a/core/dataset.h"
#include "o4a/core/progress.h"
#include "o4a/core/rng.h"
#include "o4a/sim/coverage_grid.h"
#include "o4a/sim/simulator.h"

namespace o4a {
class Config;
}

namespace o4a::sim {

struct ExplorerOptions {
  int steps = 500;  // frames per trajectory
  double random_action_prob = 0.15;
  double waypoint_min_m = 1.0;
  double waypoint_max_m = 5.0;
  double planning_margin_m = 0.08;  // keep this far beyond the agent radius from walls
  double heading_tolerance_deg = 8.0;
  // Coverage of the poses an episode's goal can take (any navigable cell, any heading;
  // the goals the data covers least fail most, BENCHMARKS.md): a waypoint is drawn from the band along the
  // walls with this probability, and on reaching one the explorer turns to a random heading with this one.
  double wall_waypoint_prob = 0.0;
  double wall_band_m = 0.25;  // the band: clearance within this of the planning margin's
  double arrival_turn_prob = 0.0;
  // Coverage seeking: each start and each waypoint is the least covered of this many random
  // draws (0 or 1: a single draw), counting the frames of earlier rounds of the collection and the
  // trajectory's own, per cell of coverage_cell_m.
  int coverage_candidates = 0;
  double coverage_cell_m = 0.5;
  bool SeeksCoverage() const { return coverage_candidates > 1; }
  bool IsValid(std::string* why) const;
};

// A planning space with the explorer's safety margin, shared by its trajectories.
NavigableSpace PlanningSpace(const World& world, const ExplorerOptions& options);

// One trajectory from a random start, reproducible from `rng` (and `covered`, the frames the
// collection holds so far, which coverage seeking avoids; none when null).
TrajectoryRecord ExploreTrajectory(const World& world, const NavigableSpace& planning,
                                   const ExplorerOptions& options, Rng& rng,
                                   const CoverageGrid* covered = nullptr);

// `collect.trajectories: auto`: the collection sizes itself from the map. Rounds of
// kCoverageRound trajectories go on until fewer than `thin_share` of the goal poses (PoseCover)
// have fewer than `min_cover` frames, or until `max_frames_per_m2` × the navigable area.
struct AutoCollection {
  bool enabled = false;
  int min_cover = 10;
  double thin_share = 0.001;
  double max_frames_per_m2 = 1000.0;
};

struct CollectOptions {
  int trajectories = 10;  // with auto: ignored
  AutoCollection automatic;
  ExplorerOptions explorer;
  int threads = 0;  // 0: all cores
  bool IsValid(std::string* why) const;
  static CollectOptions FromConfig(const Config& config);
};

struct CollectSummary {
  std::int64_t frames = 0;
  std::int64_t trajectories = 0;
  double seconds = 0.0;
  std::string stopped_because;  // auto: which criterion ended the collection; else empty
  double thin_share = -1.0;     // auto: the share of goal poses with fewer than min_cover frames at the end
  std::string BriefReport() const;
};

// The dataset attributes of an environment collected with these simulator options.
EnvironmentInfo MakeEnvironmentInfo(const std::string& name, const std::string& map_spec,
                                    const SimulatorOptions& options, std::uint64_t seed);

// Collects `options.trajectories` trajectories (or as many as `options.automatic` asks for)
// into the writer's current environment.
// Trajectory k draws from Rng(seed).Derive(kCollection).Derive(k), and with coverage seeking
// sees the frames of the rounds of kCoverageRound trajectories before its own, so the bytes
// do not depend on the thread count.
constexpr int kCoverageRound = 8;
CollectSummary CollectEnvironment(const World& world, const CollectOptions& options, std::uint64_t seed,
                                  DatasetWriter* writer, const ProgressCallback& progress);

}  // namespace o4a::sim
