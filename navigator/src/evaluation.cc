#include "o4a/navigator/evaluation.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace o4a::nav {

EpisodeResult RunEpisode(Environment& env, Policy& policy, const EpisodeSpec& spec,
                         const EpisodeOptions& options) {
  EpisodeResult r;
  r.spec = spec;
  r.method = policy.name();
  env.Teleport(spec.goal);
  const Observation goal = env.Observe();
  env.Teleport(spec.start);
  policy.Reset(goal, EpisodeContext{&env, spec.goal});
  const Point2 target = spec.goal.position();
  r.outcome.start_geodesic = spec.geodesic_m;
  double min_geodesic = env.GeodesicDistance(spec.start.position(), target);
  for (r.steps = 0; r.steps < options.max_steps; ++r.steps) {
    const Pose2 before = env.TruePose();
    const Decision d = policy.Act(env.Observe());
    if (d.status == NavStatus::kBlocked) ++r.blocked_decisions;
    ++r.outcome.decisions;
    r.outcome.turns += d.action == Action::kRotateLeft || d.action == Action::kRotateRight ? 1 : 0;
    for (const auto& c : d.candidates)
      if (c.action == Action::kForward) {
        ++r.outcome.scored_decisions;
        r.outcome.forward_masked += c.collides ? 1 : 0;
      }
    StepTrace t;
    t.pose = before;
    t.action = d.action;
    t.goal_distance = d.goal_distance;
    for (const auto& c : d.candidates) {
      t.potentials.push_back(c.total);
      t.attractors.push_back(c.attractor);
    }
    if (d.action == Action::kStop) {
      r.outcome.stopped = true;
      r.status = NavStatus::kReached;
      if (options.keep_trace) r.trace.push_back(t);
      break;
    }
    const StepResult s = env.Step(d.action);
    t.collided = s.collided;
    r.outcome.collisions += s.collided ? 1 : 0;
    const Pose2 after = env.TruePose();
    r.outcome.path_length += Distance(before.position(), after.position());
    min_geodesic = std::min(min_geodesic, env.GeodesicDistance(after.position(), target));
    if (options.keep_trace) r.trace.push_back(t);
  }
  if (!r.outcome.stopped) r.status = NavStatus::kTimeout;
  r.outcome.final_geodesic = env.GeodesicDistance(env.TruePose().position(), target);
  r.outcome.min_geodesic = min_geodesic;
  r.metrics = ComputeMetrics(r.outcome, options.success_distance_m);
  return r;
}

}  // namespace o4a::nav
