#include "dead_reckoning.h"

#include <cmath>

#include "o4a/core/errors.h"
#include "o4a/core/ik_class.h"
#include "o4a/core/pose.h"

namespace o4a::learn {

StepSizes StepSizesOf(const DatasetReader& data) {
  const auto& first = data.environments()[0];
  for (const auto& env : data.environments())
    if (env.forward_step_m != first.forward_step_m || env.rotate_step_deg != first.rotate_step_deg)
      throw InputError(data.path(), "/envs/" + env.name, "all environments must share the action step sizes");
  return {first.forward_step_m, DegToRad(first.rotate_step_deg)};
}

Motion Motion::Inverse() const {
  // p_a in j's frame: R(-theta) * (-(x, y)).
  const double c = std::cos(theta), s = std::sin(theta);
  return {-(c * x + s * y), -(-s * x + c * y), -theta};
}

Motion Motion::Then(const Motion& next) const {
  const double c = std::cos(theta), s = std::sin(theta);
  return {x + c * next.x - s * next.y, y + s * next.x + c * next.y, WrapAngle(theta + next.theta)};
}

Motion MotionOfClass(int ik_class, const StepSizes& steps) {
  switch (static_cast<IkClass>(ik_class)) {
    case IkClass::kForward:
      return {steps.forward_m, 0, 0};
    case IkClass::kLeft:
      return {0, 0, steps.rotate_rad};
    case IkClass::kRight:
      return {0, 0, -steps.rotate_rad};
    default:
      return {};
  }
}

Motion IntegrateActions(const std::vector<std::int8_t>& actions, std::int64_t a, std::int64_t j,
                        const StepSizes& steps) {
  Motion m;
  for (std::int64_t t = a; t < j; ++t) {
    switch (static_cast<Action>(actions[t])) {
      case Action::kForward:
        m.x += steps.forward_m * std::cos(m.theta);
        m.y += steps.forward_m * std::sin(m.theta);
        break;
      case Action::kRotateLeft:
        m.theta += steps.rotate_rad;
        break;
      case Action::kRotateRight:
        m.theta -= steps.rotate_rad;
        break;
      default:
        break;
    }
  }
  m.theta = WrapAngle(m.theta);
  return m;
}

int IkClassOf(const Motion& m, const StepSizes& steps, const LabelTolerance& tolerance) {
  // Exact motions of STOP, FORWARD, LEFT, RIGHT; normalised residuals pick the nearest.
  const double targets[4][3] = {
      {0, 0, 0}, {steps.forward_m, 0, 0}, {0, 0, steps.rotate_rad}, {0, 0, -steps.rotate_rad}};
  int best = 0;
  double best_score = 1.0;
  for (int k = 0; k < 4; ++k) {
    const double dp = std::hypot(m.x - targets[k][0], m.y - targets[k][1]) / tolerance.position_m;
    const double da = std::abs(WrapAngle(m.theta - targets[k][2])) / tolerance.heading_rad;
    const double score = std::max(dp, da);
    if (score <= best_score) {
      best_score = score;
      best = k + 1;
    }
  }
  return best;
}

}  // namespace o4a::learn
