#include "o4a/sim/coverage_grid.h"

#include <cmath>

#include "o4a/core/errors.h"

namespace o4a::sim {

CoverageGrid::CoverageGrid(const GridGeometry& map, double cell_m) {
  O4A_CHECK(cell_m > 0 && map.width > 0 && map.height > 0, "coverage grid: cell size > 0 on a non-empty map");
  geometry_.resolution = cell_m;
  geometry_.origin = map.origin;
  geometry_.width = static_cast<int>(std::ceil(map.width * map.resolution / cell_m));
  geometry_.height = static_cast<int>(std::ceil(map.height * map.resolution / cell_m));
  frames_.assign(static_cast<size_t>(geometry_.width) * geometry_.height, 0);
}

int CoverageGrid::CellOf(const Point2& p) const {
  int cx, cy;
  geometry_.ToCell(p, &cx, &cy);
  return geometry_.Contains(cx, cy) ? geometry_.Index(cx, cy) : -1;
}

void CoverageGrid::Add(const Point2& p) {
  const int k = CellOf(p);
  if (k >= 0) ++frames_[k];
}

int CoverageGrid::At(const Point2& p) const {
  const int k = CellOf(p);
  return k >= 0 ? frames_[k] : 0;
}

}  // namespace o4a::sim
