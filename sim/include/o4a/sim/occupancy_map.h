#pragma once
// An occupancy grid in the ROS map_server sense, and the space a disc-shaped agent can
// navigate in it. Unknown cells are walls. The navigable space is the largest
// connected region where the agent's disc fits; the rest is reported, not used.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "o4a/core/grid_geometry.h"

namespace o4a::sim {

enum class Cell : std::uint8_t { kFree = 0, kOccupied = 1, kUnknown = 2 };

class OccupancyMap {
 public:
  OccupancyMap(std::string name, GridGeometry geometry, std::vector<Cell> cells);

  const std::string& name() const { return name_; }
  const GridGeometry& geometry() const { return geometry_; }
  Cell at(int cx, int cy) const {
    return geometry_.Contains(cx, cy) ? cells_[geometry_.Index(cx, cy)] : Cell::kUnknown;
  }
  bool IsWall(int cx, int cy) const { return at(cx, cy) != Cell::kFree; }
  const std::vector<Cell>& cells() const { return cells_; }
  double FreeArea() const;

 private:
  std::string name_;
  GridGeometry geometry_;
  std::vector<Cell> cells_;
};

// Where the centre of a disc of `agent_radius` may be, on the map's grid.
struct NavigableSpace {
  GridGeometry geometry;
  double agent_radius = 0.18;
  std::vector<float> clearance;    // metres from each cell centre to the nearest wall cell
  std::vector<std::uint8_t> mask;  // 1: navigable (largest region only)

  bool IsNavigable(int cx, int cy) const {
    return geometry.Contains(cx, cy) && mask[geometry.Index(cx, cy)] != 0;
  }
  bool IsNavigable(const Point2& p) const;
  // True when the disc fits at p (in any region, not only the largest).
  bool Fits(const Point2& p) const;
  double NavigableArea() const;
};

struct NavigableReport {
  double free_area_m2 = 0.0;
  double navigable_area_m2 = 0.0;  // the kept region
  int regions = 0;                 // regions where the disc fits
  double dropped_area_m2 = 0.0;    // in the regions not kept
  int holes = 0;                   // obstacles enclosed by the kept region (≥ min area)
  int speckle_holes = 0;           // enclosed obstacles below the minimum area
};

// Builds the navigable space; throws InputError (naming `source`) when nothing is navigable.
NavigableSpace ComputeNavigableSpace(const OccupancyMap& map, double agent_radius, const std::string& source,
                                     NavigableReport* report);

// Minimum area for an enclosed obstacle to count as a hole of the free space.
constexpr double kMinHoleAreaM2 = 0.25;

}  // namespace o4a::sim
