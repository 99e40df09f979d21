#include "o4a/ros/motion_discretisation.h"

#include <cmath>
#include <limits>

namespace o4a::ros1 {

std::vector<TimedStep> StepsFromCommands(const std::vector<TwistSample>& commands,
                                         const MotionOptions& options, double timeout_s, double tick_s) {
  std::vector<TimedStep> steps;
  if (commands.empty()) return steps;
  TwistIntegrator integrator(options);
  std::vector<Action> done;
  const double t0 = commands.front().t;
  const double t_end = commands.back().t + timeout_s + 2 * tick_s;
  size_t latest = 0;
  for (std::int64_t k = 1;; ++k) {
    const double t = t0 + static_cast<double>(k) * tick_s;  // no drift from summing ticks
    if (t > t_end) break;
    while (latest + 1 < commands.size() && commands[latest + 1].t <= t) ++latest;
    const TwistSample& c = commands[latest];
    const bool live = t - c.t <= timeout_s;
    done.clear();
    integrator.Feed(live ? c.linear : 0.0, live ? c.angular : 0.0, tick_s, &done);
    for (const Action a : done) steps.push_back({t, a});
  }
  return steps;
}

std::vector<TimedStep> StepsFromOdometry(const std::vector<OdometrySample>& odometry,
                                         const MotionOptions& options) {
  std::vector<TimedStep> steps;
  const double step_m = options.forward_step_m, step_rad = DegToRad(options.rotate_step_deg);
  constexpr double kTurnHysteresis =
      0.1;  // of a step: odometry jitter at a half step turns once, not back and forth
  double travelled = 0.0, yaw = 0.0;     // along the heading; unwrapped
  std::int64_t forwards = 0, turns = 0;  // steps emitted so far (turns: left minus right)
  for (size_t i = 1; i < odometry.size(); ++i) {
    const Pose2& a = odometry[i - 1].pose;
    const Pose2& b = odometry[i].pose;
    const double dyaw = WrapAngle(b.theta - a.theta);
    const double heading = a.theta + dyaw / 2;
    travelled += (b.x - a.x) * std::cos(heading) + (b.y - a.y) * std::sin(heading);
    yaw += dyaw;
    const double t = odometry[i].t;
    for (; travelled / step_m >= static_cast<double>(forwards) + 0.5; ++forwards)
      steps.push_back({t, Action::kForward});
    for (; yaw / step_rad >= static_cast<double>(turns) + 0.5 + kTurnHysteresis; ++turns)
      steps.push_back({t, Action::kRotateLeft});
    for (; yaw / step_rad <= static_cast<double>(turns) - 0.5 - kTurnHysteresis; --turns)
      steps.push_back({t, Action::kRotateRight});
  }
  return steps;
}

namespace {

// The frame nearest to the middle of the open interval (lo, hi) (closed at an end of the
// recording), or -1.
std::int64_t MiddleFrame(const std::vector<double>& times, double lo, double hi, bool lo_closed,
                         bool hi_closed) {
  const double mid = (lo + hi) / 2;
  std::int64_t best = -1;
  double best_gap = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < times.size(); ++i) {
    const double t = times[i];
    if (t < lo || (t == lo && !lo_closed)) continue;
    if (t > hi || (t == hi && !hi_closed)) break;
    if (std::abs(t - mid) < best_gap) {
      best_gap = std::abs(t - mid);
      best = static_cast<std::int64_t>(i);
    }
  }
  return best;
}

}  // namespace

std::vector<DiscreteTrajectory> PairStepsWithFrames(const std::vector<TimedStep>& steps,
                                                    const std::vector<double>& frame_times, double start,
                                                    double end) {
  std::vector<DiscreteTrajectory> out;
  DiscreteTrajectory current;
  const auto close = [&] {
    if (current.frames.size() >= 2) out.push_back(std::move(current));
    current = {};
  };
  for (size_t k = 0; k <= steps.size(); ++k) {
    const double lo = k == 0 ? start : steps[k - 1].t;
    const double hi = k == steps.size() ? end : steps[k].t;
    const std::int64_t frame = MiddleFrame(frame_times, lo, hi, k == 0, k == steps.size());
    if (frame < 0) {
      close();
      continue;
    }
    if (!current.frames.empty()) current.actions.back() = static_cast<std::int8_t>(steps[k - 1].action);
    current.frames.push_back(frame);
    current.actions.push_back(kNoAction);
    current.states.push_back(static_cast<std::int64_t>(k));
  }
  close();
  return out;
}

}  // namespace o4a::ros1
