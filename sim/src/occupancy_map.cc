#include "o4a/sim/occupancy_map.h"

#include <opencv2/imgproc.hpp>

#include "o4a/core/errors.h"
#include "o4a/core/grid_topology.h"

namespace o4a::sim {

OccupancyMap::OccupancyMap(std::string name, GridGeometry geometry, std::vector<Cell> cells)
    : name_(std::move(name)), geometry_(geometry), cells_(std::move(cells)) {
  O4A_CHECK(cells_.size() == static_cast<size_t>(geometry_.width) * geometry_.height,
            "cell count must match the geometry");
}

double OccupancyMap::FreeArea() const {
  size_t n = 0;
  for (auto c : cells_) n += c == Cell::kFree;
  return static_cast<double>(n) * geometry_.CellArea();
}

bool NavigableSpace::IsNavigable(const Point2& p) const {
  int cx, cy;
  geometry.ToCell(p, &cx, &cy);
  return IsNavigable(cx, cy);
}

bool NavigableSpace::Fits(const Point2& p) const {
  int cx, cy;
  geometry.ToCell(p, &cx, &cy);
  return geometry.Contains(cx, cy) && clearance[geometry.Index(cx, cy)] >= agent_radius;
}

double NavigableSpace::NavigableArea() const {
  size_t n = 0;
  for (auto m : mask) n += m;
  return static_cast<double>(n) * geometry.CellArea();
}

NavigableSpace ComputeNavigableSpace(const OccupancyMap& map, double agent_radius, const std::string& source,
                                     NavigableReport* report) {
  const GridGeometry& g = map.geometry();
  NavigableSpace space;
  space.geometry = g;
  space.agent_radius = agent_radius;
  // Distance from each free cell centre to the nearest wall cell centre, minus half a
  // cell to reach that cell's boundary. The grid is padded so the outside is wall.
  cv::Mat free_mask(g.height + 2, g.width + 2, CV_8U, cv::Scalar(0));
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx)
      if (map.at(cx, cy) == Cell::kFree) free_mask.at<std::uint8_t>(cy + 1, cx + 1) = 255;
  cv::Mat dist;
  cv::distanceTransform(free_mask, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  space.clearance.assign(static_cast<size_t>(g.width) * g.height, 0.0f);
  std::vector<std::uint8_t> fits(space.clearance.size(), 0);
  for (int cy = 0; cy < g.height; ++cy) {
    for (int cx = 0; cx < g.width; ++cx) {
      const float d = dist.at<float>(cy + 1, cx + 1);
      const float c = d > 0 ? static_cast<float>((d - 0.5) * g.resolution) : 0.0f;
      space.clearance[g.Index(cx, cy)] = c;
      fits[g.Index(cx, cy)] = c >= agent_radius;
    }
  }
  const ComponentLabels regions = LabelComponents(fits, g.width, g.height, 8);
  const int keep = regions.Largest();
  if (keep < 0)
    throw InputError(source, "free space",
                     "no place where the agent (radius " + std::to_string(agent_radius) +
                         " m) fits: the map has no usable free space");
  space.mask.assign(fits.size(), 0);
  for (size_t i = 0; i < fits.size(); ++i) space.mask[i] = regions.label[i] == keep;
  if (report) {
    report->free_area_m2 = map.FreeArea();
    report->navigable_area_m2 = static_cast<double>(regions.sizes[keep]) * g.CellArea();
    report->regions = static_cast<int>(regions.sizes.size());
    std::int64_t dropped = 0;
    for (size_t l = 0; l < regions.sizes.size(); ++l)
      if (static_cast<int>(l) != keep) dropped += regions.sizes[l];
    report->dropped_area_m2 = static_cast<double>(dropped) * g.CellArea();
    const auto min_cells = static_cast<std::int64_t>(kMinHoleAreaM2 / g.CellArea());
    const GridTopology topo = ComputeGridTopology(space.mask, g.width, g.height, min_cells);
    report->holes = topo.b1;
    report->speckle_holes = topo.small_holes;
  }
  return space;
}

}  // namespace o4a::sim
