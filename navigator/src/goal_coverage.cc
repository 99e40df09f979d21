#include "o4a/navigator/goal_coverage.h"

#include <cmath>

namespace o4a::nav {

std::vector<int> CountCoveringFrames(const std::vector<Pose2>& frames, const std::vector<Pose2>& goals,
                                     const GoalCoverageOptions& options) {
  const double r2 = options.radius_m * options.radius_m, max_turn = DegToRad(options.heading_deg);
  std::vector<int> out;
  out.reserve(goals.size());
  for (const Pose2& g : goals) {
    int n = 0;
    for (const Pose2& f : frames) {
      const double dx = f.x - g.x, dy = f.y - g.y;
      n += dx * dx + dy * dy < r2 && std::abs(WrapAngle(f.theta - g.theta)) < max_turn;
    }
    out.push_back(n);
  }
  return out;
}

const std::vector<std::string>& CoverageBucketNames() {
  static const std::vector<std::string> names{"0", "1-9", "10-19", "20+"};
  return names;
}

const std::string& CoverageBucket(int frames) {
  const auto& names = CoverageBucketNames();
  return names[frames <= 0 ? 0 : frames < 10 ? 1 : frames < 20 ? 2 : 3];
}

}  // namespace o4a::nav
