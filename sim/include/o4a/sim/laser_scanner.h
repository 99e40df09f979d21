#pragma once
// A planar laser scanner at the agent's centre, raycast on the occupancy grid.
#include <string>

#include "o4a/core/observation.h"
#include "o4a/core/pose.h"
#include "o4a/sim/occupancy_map.h"

namespace o4a::sim {

class LaserScanner {
 public:
  struct Options {
    int beams = 181;
    double fov_deg = 180.0;  // centred on the heading
    double range_max_m = 4.0;
    bool IsValid(std::string* why) const;
  };
  LaserScanner(const OccupancyMap& map, Options options);
  LaserScan Scan(const Pose2& pose) const { return Scan(pose, options_.range_max_m); }
  // Out to range_m at most (cheaper, for probes of what lies near).
  LaserScan Scan(const Pose2& pose, double range_m) const;
  const Options& options() const { return options_; }

 private:
  const OccupancyMap& map_;
  Options options_;
};

}  // namespace o4a::sim
