#include "sim/sim_test_util.h"

#include <cmath>
#include <vector>

namespace o4a::test {

sim::OccupancyMap Room(double w, double h, double res) {
  GridGeometry g;
  g.resolution = res;
  g.origin = {-0.1, -0.1};
  g.width = static_cast<int>(std::lround((w + 0.2) / res));
  g.height = static_cast<int>(std::lround((h + 0.2) / res));
  std::vector<sim::Cell> cells(static_cast<size_t>(g.width) * g.height, sim::Cell::kOccupied);
  sim::OccupancyMap map("room", g, cells);
  FillRect(&map, 0, 0, w, h, sim::Cell::kFree);
  return map;
}

void FillRect(sim::OccupancyMap* map, double x0, double y0, double x1, double y1, sim::Cell c) {
  const GridGeometry& g = map->geometry();
  std::vector<sim::Cell> cells = map->cells();
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx) {
      const Point2 p = g.CellCenter(cx, cy);
      if (p.x > x0 && p.x < x1 && p.y > y0 && p.y < y1) cells[g.Index(cx, cy)] = c;
    }
  *map = sim::OccupancyMap(map->name(), g, cells);
}

}  // namespace o4a::test
