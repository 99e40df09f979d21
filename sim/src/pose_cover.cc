#include "o4a/sim/pose_cover.h"

#include <algorithm>
#include <cmath>

namespace o4a::sim {

PoseCover::PoseCover(const NavigableSpace& space) {
  const GridGeometry& g = space.geometry;
  grid_origin_ = g.origin;
  grid_w_ = static_cast<int>(std::ceil(g.width * g.resolution / kStepM));
  grid_h_ = static_cast<int>(std::ceil(g.height * g.resolution / kStepM));
  place_index_.assign(static_cast<size_t>(grid_w_) * grid_h_, -1);
  for (int y = 0; y < grid_h_; ++y)
    for (int x = 0; x < grid_w_; ++x) {
      const Point2 p{grid_origin_.x + (x + 0.5) * kStepM, grid_origin_.y + (y + 0.5) * kStepM};
      if (!space.IsNavigable(p)) continue;
      place_index_[static_cast<size_t>(y) * grid_w_ + x] = static_cast<std::int32_t>(places_.size());
      places_.push_back(p);
    }
  cover_.assign(places_.size() * kHeadings, 0);
}

void PoseCover::Add(const Pose2& frame) {
  const int reach = static_cast<int>(std::ceil(kRadiusM / kStepM));
  const int cx = static_cast<int>(std::floor((frame.x - grid_origin_.x) / kStepM));
  const int cy = static_cast<int>(std::floor((frame.y - grid_origin_.y) / kStepM));
  // The headings within 30° of the frame's (strictly, as tools/coverage.py counts them).
  std::vector<int> headings;
  for (int h = 0; h < kHeadings; ++h) {
    const double heading = -kPi + h * 2 * kPi / kHeadings;
    if (std::abs(WrapAngle(frame.theta - heading)) < DegToRad(kHeadingDeg)) headings.push_back(h);
  }
  for (int y = std::max(0, cy - reach); y <= std::min(grid_h_ - 1, cy + reach); ++y)
    for (int x = std::max(0, cx - reach); x <= std::min(grid_w_ - 1, cx + reach); ++x) {
      const std::int32_t place = place_index_[static_cast<size_t>(y) * grid_w_ + x];
      if (place < 0 || Distance(places_[place], frame.position()) > kRadiusM) continue;
      for (const int h : headings) ++cover_[static_cast<size_t>(place) * kHeadings + h];
    }
}

double PoseCover::ShareBelow(int frames) const {
  if (cover_.empty()) return 1.0;
  const auto thin =
      std::count_if(cover_.begin(), cover_.end(), [frames](std::int32_t c) { return c < frames; });
  return static_cast<double>(thin) / static_cast<double>(cover_.size());
}

}  // namespace o4a::sim
