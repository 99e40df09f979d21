#pragma once
// Procedural floor plans ("random:seed=S,area=A,layout=rooms|open,loops=yes|no"): a
// building split into rooms by binary space partitioning, doors between sibling rooms
// (sometimes two, which makes loops), and furniture islands in large rooms (holes in the
// free space). layout=open keeps the rooms large (halls with up to three islands each);
// loops=no gives every wall one door and no islands, so the free space has no hole.
#include <cstdint>
#include <string>

#include "o4a/sim/occupancy_map.h"

namespace o4a::sim {

enum class RandomLayout { kRooms, kOpen };

struct RandomFloorPlanSpec {
  std::uint64_t seed = 0;
  double area_m2 = 100.0;  // target free area
  double resolution = 0.05;
  RandomLayout layout = RandomLayout::kRooms;
  bool loops = true;
  bool IsValid(std::string* why) const;
};

// Parses "random", "random:seed=3", "random:seed=3,area=90,layout=open,loops=no"; InputError
// otherwise.
RandomFloorPlanSpec ParseRandomFloorPlanSpec(const std::string& spec);
OccupancyMap GenerateRandomFloorPlan(const RandomFloorPlanSpec& spec);

}  // namespace o4a::sim
