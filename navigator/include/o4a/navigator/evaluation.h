#pragma once
// Running navigation episodes against the Environment interface (the simulator implements
// it; the navigator never includes it): one episode at a time, with its full trace.
#include <functional>
#include <string>
#include <vector>

#include "o4a/core/environment.h"
#include "o4a/navigator/metrics.h"
#include "o4a/navigator/policy.h"

namespace o4a::nav {

struct EpisodeSpec {
  std::string bin;  // easy | medium | hard | very_hard
  Pose2 start, goal;
  double geodesic_m = 0;  // d0
};

struct EpisodeOptions {
  int max_steps = 500;  // paper §IV-A
  double success_distance_m = 1.0;
  bool keep_trace = true;  // poses, actions and potentials of every step
};

struct StepTrace {
  Pose2 pose;  // before the action
  Action action = Action::kStop;
  bool collided = false;
  double goal_distance = 0;        // the method's own distance to the goal
  std::vector<double> potentials;  // per candidate (F, L, R), O4A only
  std::vector<double> attractors;  // the attractor term of each candidate (its p+ or d_G), O4A only
};

struct EpisodeResult {
  EpisodeSpec spec;
  std::string method;
  NavStatus status = NavStatus::kRunning;  // kReached (STOPped), kTimeout
  int steps = 0;
  int blocked_decisions = 0;
  EpisodeOutcome outcome;
  EpisodeMetrics metrics;
  std::vector<StepTrace> trace;
};

// Teleports to the goal to take the goal views, then to the start, and runs the policy until
// it STOPs or max_steps. NumericalError from the policy propagates.
EpisodeResult RunEpisode(Environment& env, Policy& policy, const EpisodeSpec& spec,
                         const EpisodeOptions& options);

}  // namespace o4a::nav
