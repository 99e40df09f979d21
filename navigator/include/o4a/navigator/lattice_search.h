#pragma once
// The shortest sequence of the agent's own motions (steps of forward_step_m, turns of
// rotate_step_deg) that the laser box lets through and that hit no wall, from a pose to
// anywhere within `reach_m` of a target by the geodesic: A* on the motion lattice, with the
// geodesic as its heuristic and the environment's ground truth (Environment::ProbeAt) at the
// poses it tries. The shortest-path oracle needs it
// where the geodesic, planned for the agent's disc, threads a gap the 0.5 m box never passes.
#include <optional>
#include <vector>

#include "o4a/core/collision_checker.h"
#include "o4a/core/environment.h"

namespace o4a::nav {

// Whether a FORWARD from `pose` is free by the box and the disc (Environment::ProbeAt); empty
// when the environment cannot probe other poses.
std::optional<bool> ForwardFreeAt(const Environment& env, const CollisionChecker& collision,
                                  const Pose2& pose);

struct LatticeSearchOptions {
  double forward_step_m = 0.25;
  double rotate_step_deg = 15.0;
  double turn_cost_m = 0.03;  // per turn, so that of two paths as long the one with fewer turns wins
  int max_states = 40000;     // poses expanded before the search gives up
};

struct LatticePath {
  std::vector<Action> actions;  // empty when none was found (or the environment cannot probe other poses)
  int expanded = 0;             // poses expanded
};

LatticePath SearchLatticePath(const Environment& env, const CollisionChecker& collision, const Pose2& start,
                              const Point2& target, double reach_m, const LatticeSearchOptions& options = {});

}  // namespace o4a::nav
