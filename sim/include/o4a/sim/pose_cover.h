#pragma once
// How well a collection covers the poses a navigation goal can take: every 0.25 m of the
// navigable space × 12 headings, a pose's cover is the frames within 0.5 m and 30° of it —
// the views h has seen of that place, looking that way: tools/coverage.py's measure, whose thin
// goals are where navigation fails (BENCHMARKS.md). The places here are the centres of 0.25 m
// cells, the tool's are every fifth pixel, so the shares differ somewhat (on one apartment
// collection, 0.003 here and 0.006 there under 10 frames). The collector may use the map (it is
// the data-collection policy); learning never sees this.
#include <cstdint>
#include <vector>

#include "o4a/core/pose.h"
#include "o4a/sim/occupancy_map.h"

namespace o4a::sim {

class PoseCover {
 public:
  explicit PoseCover(const NavigableSpace& space);
  void Add(const Pose2& frame);
  // The share of poses covered by fewer than `frames` frames.
  double ShareBelow(int frames) const;
  std::int64_t poses() const { return static_cast<std::int64_t>(cover_.size()); }

  static constexpr double kStepM = 0.25, kRadiusM = 0.5, kHeadingDeg = 30.0;
  static constexpr int kHeadings = 12;

 private:
  std::vector<Point2> places_;             // the sampled navigable places
  std::vector<std::int32_t> place_index_;  // per sample-grid cell: its place, or -1
  int grid_w_ = 0, grid_h_ = 0;
  Point2 grid_origin_;
  std::vector<std::int32_t> cover_;  // places × headings
};

}  // namespace o4a::sim
