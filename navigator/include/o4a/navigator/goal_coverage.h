#pragma once
// How well a dataset covers an episode's goal: the frames recorded near the goal pose, looking
// the same way — the views h has seen of it. O4A succeeds far less often on goals its data
// hardly holds (BENCHMARKS.md, "What still fails, and why"), so the evaluation reports success by coverage.
// Evaluation side only: it reads the dataset's true poses, which the navigator never sees.
#include <string>
#include <vector>

#include "o4a/core/pose.h"

namespace o4a::nav {

struct GoalCoverageOptions {
  double radius_m = 0.5;
  double heading_deg = 30.0;
};

// Per goal: how many of `frames` lie within radius_m of it and within heading_deg of its heading.
std::vector<int> CountCoveringFrames(const std::vector<Pose2>& frames, const std::vector<Pose2>& goals,
                                     const GoalCoverageOptions& options = {});

// The coverage buckets the report uses: "0", "1-9", "10-19", "20+".
const std::vector<std::string>& CoverageBucketNames();
const std::string& CoverageBucket(int frames);

}  // namespace o4a::nav
