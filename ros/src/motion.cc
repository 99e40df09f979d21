#include "o4a/ros/motion.h"

#include <cmath>

namespace o4a::ros1 {

bool MotionOptions::IsValid(std::string* why) const {
  const auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(forward_step_m > 0)) return fail("forward_step_m must be > 0");
  if (!(rotate_step_deg > 0 && rotate_step_deg < 180)) return fail("rotate_step_deg must be in (0, 180)");
  if (!(linear_speed > 0)) return fail("linear_speed must be > 0");
  if (!(angular_speed > 0)) return fail("angular_speed must be > 0");
  return true;
}

TimedTwist ActionTwist(Action action, const MotionOptions& options) {
  TimedTwist t;
  const double turn = DegToRad(options.rotate_step_deg) / options.angular_speed;
  switch (action) {
    case Action::kStop:
      break;
    case Action::kForward:
      t.linear = options.linear_speed;
      t.duration_s = options.forward_step_m / options.linear_speed;
      break;
    case Action::kRotateLeft:
      t.angular = options.angular_speed;
      t.duration_s = turn;
      break;
    case Action::kRotateRight:
      t.angular = -options.angular_speed;
      t.duration_s = turn;
      break;
  }
  return t;
}

TwistIntegrator::TwistIntegrator(const MotionOptions& options)
    : step_m_(options.forward_step_m), step_rad_(DegToRad(options.rotate_step_deg)) {}

void TwistIntegrator::Feed(double linear, double angular, double dt, std::vector<Action>* steps) {
  if (linear == 0.0 && angular == 0.0) {
    if (distance_ >= 0.5 * step_m_) steps->push_back(Action::kForward);
    if (yaw_ >= 0.5 * step_rad_) steps->push_back(Action::kRotateLeft);
    if (yaw_ <= -0.5 * step_rad_) steps->push_back(Action::kRotateRight);
    distance_ = yaw_ = 0.0;
    return;
  }
  if (dt <= 0) return;
  distance_ += std::max(0.0, linear) * dt;
  yaw_ += angular * dt;
  for (; distance_ >= step_m_; distance_ -= step_m_) steps->push_back(Action::kForward);
  for (; yaw_ >= step_rad_; yaw_ -= step_rad_) steps->push_back(Action::kRotateLeft);
  for (; yaw_ <= -step_rad_; yaw_ += step_rad_) steps->push_back(Action::kRotateRight);
}

}  // namespace o4a::ros1
