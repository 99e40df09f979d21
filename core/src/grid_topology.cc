#include "o4a/core/grid_topology.h"

#include <algorithm>

#include "o4a/core/errors.h"

namespace o4a {

int ComponentLabels::Largest() const {
  if (sizes.empty()) return -1;
  return static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
}

ComponentLabels LabelComponents(const std::vector<std::uint8_t>& mask, int width, int height,
                                int connectivity) {
  O4A_CHECK(connectivity == 4 || connectivity == 8, "connectivity must be 4 or 8");
  O4A_CHECK(mask.size() == static_cast<size_t>(width) * height, "mask size mismatch");
  ComponentLabels out;
  out.label.assign(mask.size(), -1);
  std::vector<std::int32_t> stack;
  static const int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static const int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  for (int start = 0; start < width * height; ++start) {
    if (!mask[start] || out.label[start] >= 0) continue;
    const std::int32_t id = static_cast<std::int32_t>(out.sizes.size());
    std::int64_t count = 0;
    stack.push_back(start);
    out.label[start] = id;
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      ++count;
      const int cx = c % width, cy = c / width;
      for (int k = 0; k < connectivity; ++k) {
        const int nx = cx + kDx[k], ny = cy + kDy[k];
        if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
        const int n = ny * width + nx;
        if (mask[n] && out.label[n] < 0) {
          out.label[n] = id;
          stack.push_back(n);
        }
      }
    }
    out.sizes.push_back(count);
  }
  return out;
}

GridTopology ComputeGridTopology(const std::vector<std::uint8_t>& free, int width, int height,
                                 std::int64_t min_hole_cells) {
  GridTopology topo;
  topo.b0 = static_cast<int>(LabelComponents(free, width, height, 8).sizes.size());
  std::vector<std::uint8_t> blocked(free.size());
  for (size_t i = 0; i < free.size(); ++i) blocked[i] = free[i] ? 0 : 1;
  const ComponentLabels holes = LabelComponents(blocked, width, height, 4);
  // A blocked component touching the border is the outside, not a hole.
  std::vector<bool> outside(holes.sizes.size(), false);
  for (int x = 0; x < width; ++x) {
    for (int y : {0, height - 1}) {
      const int l = holes.label[y * width + x];
      if (l >= 0) outside[l] = true;
    }
  }
  for (int y = 0; y < height; ++y) {
    for (int x : {0, width - 1}) {
      const int l = holes.label[y * width + x];
      if (l >= 0) outside[l] = true;
    }
  }
  for (size_t l = 0; l < holes.sizes.size(); ++l) {
    if (outside[l]) continue;
    if (holes.sizes[l] >= min_hole_cells)
      topo.hole_cells.push_back(holes.sizes[l]);
    else
      ++topo.small_holes;
  }
  std::sort(topo.hole_cells.rbegin(), topo.hole_cells.rend());
  topo.b1 = static_cast<int>(topo.hole_cells.size());
  return topo;
}

}  // namespace o4a
