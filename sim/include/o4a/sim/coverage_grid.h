#pragma once
// Frames per coarse cell of a map: where a collection has already been, so that a
// coverage-seeking explorer can start and aim where the data is thinnest (the goals the
// dataset covers least are where navigation fails: BENCHMARKS.md, "What still fails, and why").
#include <vector>

#include "o4a/core/grid_geometry.h"
#include "o4a/core/pose.h"

namespace o4a::sim {

class CoverageGrid {
 public:
  // Cells of `cell_m` metres over the extent of `map`.
  CoverageGrid(const GridGeometry& map, double cell_m);
  void Add(const Point2& p);  // one frame at p
  // Frames counted in p's cell; 0 outside the map.
  int At(const Point2& p) const;

 private:
  int CellOf(const Point2& p) const;  // -1 outside
  GridGeometry geometry_;
  std::vector<int> frames_;
};

}  // namespace o4a::sim
