#include "o4a/sim/moved_furniture.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "o4a/core/grid_topology.h"
#include "o4a/core/rng.h"
#include "o4a/core/shuffle.h"

namespace o4a::sim {

std::string FurnitureChanges::BriefReport() const {
  std::ostringstream s;
  s << "moved furniture: " << removed << " removed, " << added << " added";
  return s.str();
}

namespace {

constexpr double kMaxIslandM2 = 2.0;
constexpr double kRoomAroundM = 0.6;

// The occupied components that touch neither unknown cells nor the map's edge and are small.
std::vector<std::vector<std::int64_t>> SmallIslands(const OccupancyMap& map) {
  const GridGeometry& g = map.geometry();
  std::vector<std::uint8_t> occupied(map.cells().size());
  for (size_t i = 0; i < occupied.size(); ++i) occupied[i] = map.cells()[i] == Cell::kOccupied;
  const ComponentLabels labels = LabelComponents(occupied, g.width, g.height, 4);
  std::vector<std::vector<std::int64_t>> cells(labels.sizes.size());
  std::vector<std::uint8_t> open(labels.sizes.size(), 0);  // touches the edge or unknown space
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      const std::int32_t l = labels.label[g.Index(x, y)];
      if (l < 0) continue;
      cells[l].push_back(g.Index(x, y));
      if (x == 0 || y == 0 || x == g.width - 1 || y == g.height - 1) open[l] = 1;
      for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
        if (map.at(x + dx, y + dy) == Cell::kUnknown) open[l] = 1;
    }
  std::vector<std::vector<std::int64_t>> out;
  for (size_t l = 0; l < cells.size(); ++l)
    if (!open[l] && static_cast<double>(cells[l].size()) * g.CellArea() < kMaxIslandM2)
      out.push_back(cells[l]);
  return out;
}

}  // namespace

OccupancyMap MoveFurniture(const OccupancyMap& map, int k, double agent_radius, std::uint64_t seed,
                           FurnitureChanges* changes) {
  FurnitureChanges c;
  Rng rng = Rng(seed).Derive(0x6675726eULL);  // "furn"
  std::vector<Cell> cells = map.cells();
  const GridGeometry& g = map.geometry();
  auto islands = SmallIslands(map);
  Shuffle(&rng, &islands);
  for (int i = 0; i < k && i < static_cast<int>(islands.size()); ++i, ++c.removed)
    for (const std::int64_t cell : islands[i]) cells[cell] = Cell::kFree;

  // A box goes where the disc fits with room to spare all round it, so passages stay open.
  const OccupancyMap cleared(map.name(), g, cells);
  NavigableReport ignored;
  const NavigableSpace space = ComputeNavigableSpace(cleared, agent_radius, map.name(), &ignored);
  std::vector<std::int64_t> roomy;
  for (std::int64_t i = 0; i < static_cast<std::int64_t>(space.mask.size()); ++i)
    if (space.mask[i] && space.clearance[i] >= agent_radius + kRoomAroundM + 0.3) roomy.push_back(i);
  for (int attempt = 0; c.added < k && attempt < 50 * k && !roomy.empty(); ++attempt) {
    const std::int64_t at = roomy[rng.UniformInt(roomy.size())];
    const double half_w = rng.Uniform(0.15, 0.3), half_h = rng.Uniform(0.15, 0.3);
    const Point2 centre = g.CellCenter(static_cast<int>(at % g.width), static_cast<int>(at / g.width));
    bool clear = true;  // not on a box already placed
    std::vector<std::int64_t> footprint;
    int x0, y0, x1, y1;
    g.ToCell({centre.x - half_w, centre.y - half_h}, &x0, &y0);
    g.ToCell({centre.x + half_w, centre.y + half_h}, &x1, &y1);
    for (int y = std::max(0, y0); y <= std::min(g.height - 1, y1); ++y)
      for (int x = std::max(0, x0); x <= std::min(g.width - 1, x1); ++x) {
        clear = clear && cells[g.Index(x, y)] == Cell::kFree;
        footprint.push_back(g.Index(x, y));
      }
    if (!clear || footprint.empty()) continue;
    for (const std::int64_t cell : footprint) cells[cell] = Cell::kOccupied;
    ++c.added;
  }
  if (changes) *changes = c;
  return OccupancyMap(map.name(), g, std::move(cells));
}

}  // namespace o4a::sim
