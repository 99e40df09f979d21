#pragma once
// Small hand-made maps for the simulator tests.
#include "o4a/sim/occupancy_map.h"

namespace o4a::test {

// A w×h metre room with 0.1 m outer walls at `res` m per cell; the free interior spans
// [0, w] × [0, h] in world coordinates.
sim::OccupancyMap Room(double w, double h, double res = 0.05);
// Sets every cell whose centre lies inside the rectangle (world coordinates).
void FillRect(sim::OccupancyMap* map, double x0, double y0, double x1, double y1, sim::Cell c);

}  // namespace o4a::test
