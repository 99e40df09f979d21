#pragma once
// The interface evaluation runs against (DESIGN.md): observations and actions, plus
// ground-truth queries that only metrics may use. The simulator implements it; a real
// robot's bridge could too (without the ground truth).
#include <cstdint>

#include "o4a/core/observation.h"
#include "o4a/core/pose.h"

namespace o4a {

struct StepResult {
  bool collided = false;  // a FORWARD that did not move because of a wall
};

struct PoseProbe {
  LaserScan scan;
  bool forward_collides = false;  // a FORWARD from the pose would hit a wall (the agent's disc)
};

class Environment {
 public:
  virtual ~Environment() = default;

  virtual Observation Observe() const = 0;
  virtual StepResult Step(Action action) = 0;

  // Ground truth, for metrics and oracles only.
  virtual Pose2 TruePose() const = 0;
  virtual void Teleport(const Pose2& pose) = 0;
  // Called before each evaluation episode with a seed of its own: an environment with random
  // parts (actuation noise) reseeds them, so that an episode does not depend on the thread that ran it.
  virtual void BeginEpisode(std::uint64_t seed) { (void)seed; }
  // Shortest collision-free path length between two positions; +inf if unreachable.
  virtual double GeodesicDistance(const Point2& from, const Point2& to) const = 0;
  // The next corner of that shortest path (for the shortest-path follower); `to` itself
  // when it is in sight. The default walks straight at the goal.
  virtual Point2 NextWaypoint(const Point2& from, const Point2& to) const {
    (void)from;
    return to;
  }
  // What the robot's laser would return at another pose, out to `range_m` (a return beyond is
  // none), and whether a FORWARD from there would move: for oracles that plan with the robot's
  // own collision check. False when the environment cannot say (the default).
  virtual bool ProbeAt(const Pose2& pose, double range_m, PoseProbe* probe) const {
    (void)pose;
    (void)range_m;
    (void)probe;
    return false;
  }
};

}  // namespace o4a
