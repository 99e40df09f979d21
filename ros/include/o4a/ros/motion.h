#pragma once
// Discrete actions <-> velocity commands, the ROS-free half of both nodes. The navigator
// drives each action as a timed twist followed by a stop; the simulated robot integrates
// the twists it receives and takes the paper's discrete steps (FORWARD 0.25 m, turns 15°)
// once enough motion has accumulated, so its views match the ones the bundle was trained on.
#include <string>
#include <vector>

#include "o4a/core/pose.h"

namespace o4a::ros1 {

struct MotionOptions {
  double forward_step_m = 0.25;   // paper §IV-A
  double rotate_step_deg = 15.0;  // paper §IV-A
  double linear_speed = 0.5;      // m/s of a FORWARD
  double angular_speed = 1.0;     // rad/s of a turn
  bool IsValid(std::string* why) const;
};

// One velocity command held for `duration_s`, then a stop.
struct TimedTwist {
  double linear = 0.0;   // m/s, along the robot's x
  double angular = 0.0;  // rad/s, positive to the left
  double duration_s = 0.0;
};

// The twist that moves the robot by one discrete `action` (STOP: zero for zero seconds).
TimedTwist ActionTwist(Action action, const MotionOptions& options);

// Integrates twists into discrete steps. Rounding happens at a stop: a remainder of at
// least half a step becomes one more step, anything less is dropped, so a timed twist
// whose delivery jitters by under half its length yields exactly one step.
class TwistIntegrator {
 public:
  explicit TwistIntegrator(const MotionOptions& options);
  // Hold (linear, angular) for dt seconds; appends the steps completed to `steps`. A zero
  // twist is a stop. Backward motion (linear < 0) has no discrete action and is ignored.
  void Feed(double linear, double angular, double dt, std::vector<Action>* steps);
  double pending_distance() const { return distance_; }
  double pending_yaw() const { return yaw_; }

 private:
  double step_m_, step_rad_;
  double distance_ = 0.0, yaw_ = 0.0;
};

}  // namespace o4a::ros1
