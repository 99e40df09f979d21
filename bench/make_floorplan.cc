// Writes the shared benchmark point sets (gen_floorplan.py, ported bit-exactly for 2-D) as
// .npy: floor_N{N}_2d.npy and, for N ≤ 20,000, floor_N{N}_10d.npy.
// usage: o4a_make_floorplan OUTDIR N...
#include <cstdio>
#include <string>

#include "floorplan_points.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s OUTDIR N...\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  for (int i = 2; i < argc; ++i) {
    const long long n = std::stoll(argv[i]);
    const o4a::PointTable p = o4a::test::FloorPlanPoints(n);
    o4a::WritePointTableNpy(p, dir + "/floor_N" + argv[i] + "_2d.npy");
    if (n <= 20000)
      o4a::WritePointTableNpy(o4a::test::LiftFloorPlan(p), dir + "/floor_N" + argv[i] + "_10d.npy");
  }
  return 0;
}
