#pragma once
// Semi-static objects (the paper's stated limitation): the building after the collection, with
// a few small obstacles taken away and a few new ones put in. `o4a navigate eval --changes K`
// navigates in it with models trained on the building as it was.
#include <cstdint>
#include <string>

#include "o4a/sim/occupancy_map.h"

namespace o4a::sim {

struct FurnitureChanges {
  int removed = 0;  // small islands (furniture) cleared
  int added = 0;    // new boxes
  std::string BriefReport() const;
};

// Removes up to `k` of the map's islands under 2 m² (obstacles inside free space), and adds `k`
// boxes 0.3–0.6 m a side, each where the agent's disc has 0.6 m of room around the box so that it
// never closes a passage (the navigable space stays one region). Reproducible from `seed`; the
// map keeps its name.
OccupancyMap MoveFurniture(const OccupancyMap& map, int k, double agent_radius, std::uint64_t seed,
                           FurnitureChanges* changes);

}  // namespace o4a::sim
