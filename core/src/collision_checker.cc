#include "o4a/core/collision_checker.h"

#include <cmath>

#include "o4a/core/errors.h"

namespace o4a {

bool CollisionChecker::Options::IsValid(std::string* why) const {
  if (!(half_width_m > 0.0) || !(length_m > 0.0)) {
    if (why) *why = "collision box half_width_m and length_m must be positive";
    return false;
  }
  return true;
}

CollisionChecker::CollisionChecker(Options options) : options_(options) {
  std::string why;
  O4A_CHECK(options_.IsValid(&why), why);
}

bool CollisionChecker::IsBlocked(const LaserScan& scan, Action action) const {
  return action == Action::kForward && ForwardBlocked(scan);
}

double CollisionChecker::Reach() const { return std::hypot(options_.length_m, options_.half_width_m) + 0.05; }

bool CollisionChecker::ForwardBlocked(const LaserScan& scan) const {
  for (size_t k = 0; k < scan.ranges.size(); ++k) {
    const double r = scan.ranges[k];
    if (!(r < scan.range_max)) continue;  // no return on this beam
    const double a = scan.angle_min + static_cast<double>(k) * scan.angle_increment;
    const double x = r * std::cos(a);
    const double y = r * std::sin(a);
    if (x > 0.0 && x < options_.length_m && std::abs(y) < options_.half_width_m) return true;
  }
  return false;
}

}  // namespace o4a
