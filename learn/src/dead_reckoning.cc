#include "dead_reckoning.h"

#include <cmath>

namespace o4a::learn {

Motion Motion::Inverse() const {
  // p_a in j's frame: R(-theta) * (-(x, y)).
  const double c = std::cos(theta), s = std::sin(theta);
  return {-(c * x + s * y), -(-s * x + c * y), -theta};
}

Motion IntegrateActions(const std::vector<std::int8_t>& actions, std::int64_t a, std::int64_t j, const StepSizes& steps) {
  Motion m;
  for (std::int64_t t = a; t < j; ++t) {
    switch (actions[t]) {
      case 1: m.x += steps.forward_m * std::cos(m.theta); m.y += steps.forward_m * std::sin(m.theta); break;
      case 2: m.theta += steps.rotate_rad; break;
      case 3: m.theta -= steps.rotate_rad; break;
      default: break;
    }
  }
  m.theta = std::remainder(m.theta, 2 * 3.14159265358979323846);
  return m;
}

int IkClassOf(const Motion& m, const StepSizes& steps) {
  const double eps = 1e-3;
  const bool still = std::hypot(m.x, m.y) < eps;
  if (still && std::abs(m.theta) < eps) return 1;
  if (std::abs(m.theta) < eps && std::abs(m.x - steps.forward_m) < eps && std::abs(m.y) < eps) return 2;
  if (still && std::abs(m.theta - steps.rotate_rad) < eps) return 3;
  if (still && std::abs(m.theta + steps.rotate_rad) < eps) return 4;
  return 0;
}

}  // namespace o4a::learn
