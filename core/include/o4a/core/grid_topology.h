#pragma once
// Connected components and Betti numbers of a binary grid (free space of a map).
// Free cells are 8-connected and the complement 4-connected, the pairing under which
// the digital Euler characteristic is b0 - b1 (so b1 counts enclosed obstacles).
#include <cstdint>
#include <vector>

namespace o4a {

struct ComponentLabels {
  std::vector<std::int32_t> label;  // per cell; -1 where the mask is 0
  std::vector<std::int64_t> sizes;  // cells per component, indexed by label
  int Largest() const;              // -1 when there are none
};

// 4- or 8-connected labelling of the cells where mask != 0.
ComponentLabels LabelComponents(const std::vector<std::uint8_t>& mask, int width, int height,
                                int connectivity);

struct GridTopology {
  int b0 = 0;                            // components of the free space
  int b1 = 0;                            // holes with at least min_hole_cells cells
  std::vector<std::int64_t> hole_cells;  // size of each counted hole, largest first
  int small_holes = 0;                   // holes below the minimum (speckle)
};

GridTopology ComputeGridTopology(const std::vector<std::uint8_t>& free, int width, int height,
                                 std::int64_t min_hole_cells);

}  // namespace o4a
