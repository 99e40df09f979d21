#include "o4a/sim/laser_scanner.h"

#include <algorithm>

#include "o4a/core/errors.h"
#include "o4a/sim/renderer.h"

namespace o4a::sim {

bool LaserScanner::Options::IsValid(std::string* why) const {
  if (beams < 2 || !(fov_deg >= 180.0 && fov_deg <= 360.0) || !(range_max_m > 0.0)) {
    if (why) *why = "scan needs >= 2 beams, a field of view of 180..360 degrees and a positive range";
    return false;
  }
  return true;
}

LaserScanner::LaserScanner(const OccupancyMap& map, Options options) : map_(map), options_(options) {
  std::string why;
  O4A_CHECK(options_.IsValid(&why), why);
}

LaserScan LaserScanner::Scan(const Pose2& pose, double range_m) const {
  const double range = std::min(range_m, options_.range_max_m);
  LaserScan scan;
  const double fov = DegToRad(options_.fov_deg);
  scan.angle_min = -fov / 2.0;
  scan.angle_increment = fov / (options_.beams - 1);
  scan.range_max = range;
  scan.ranges.resize(static_cast<size_t>(options_.beams));
  for (int k = 0; k < options_.beams; ++k) {
    const double a = pose.theta + scan.angle_min + k * scan.angle_increment;
    const RayHit hit = CastRay(map_, pose.position(), a, range);
    scan.ranges[k] = static_cast<float>(std::min(hit.distance, range));
  }
  return scan;
}

}  // namespace o4a::sim
