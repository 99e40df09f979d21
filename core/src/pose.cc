#include "o4a/core/pose.h"

#include <cmath>

namespace o4a {

double WrapAngle(double rad) {
  double r = std::fmod(rad + kPi, 2.0 * kPi);
  if (r <= 0.0) r += 2.0 * kPi;
  return r - kPi;
}

double Distance(const Point2& a, const Point2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

std::string_view ActionName(Action a) {
  switch (a) {
    case Action::kStop:
      return "STOP";
    case Action::kForward:
      return "FORWARD";
    case Action::kRotateLeft:
      return "ROTATE_LEFT";
    case Action::kRotateRight:
      return "ROTATE_RIGHT";
  }
  return "?";
}

std::optional<Action> ActionFromId(int id) {
  if (id < 0 || id >= kNumActions) return std::nullopt;
  return static_cast<Action>(id);
}

}  // namespace o4a
