#pragma once
// Placement of a 2-D grid in the map frame (ROS map_server convention: origin is the
// lower-left corner of cell (0, 0); cell y grows upwards).
#include <cmath>

#include "o4a/core/pose.h"

namespace o4a {

struct GridGeometry {
  int width = 0;
  int height = 0;
  double resolution = 0.05;  // metres per cell
  Point2 origin;             // world position of the lower-left corner of cell (0, 0)

  bool Contains(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < width && cy < height; }
  int Index(int cx, int cy) const { return cy * width + cx; }
  Point2 CellCenter(int cx, int cy) const {
    return {origin.x + (cx + 0.5) * resolution, origin.y + (cy + 0.5) * resolution};
  }
  // Cell containing a world point (may lie outside the grid).
  void ToCell(const Point2& p, int* cx, int* cy) const {
    *cx = static_cast<int>(std::floor((p.x - origin.x) / resolution));
    *cy = static_cast<int>(std::floor((p.y - origin.y) / resolution));
  }
  double CellArea() const { return resolution * resolution; }
};

}  // namespace o4a
