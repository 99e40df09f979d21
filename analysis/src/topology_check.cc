#include "o4a/analysis/topology_check.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "o4a/analysis/neighbor_graph.h"
#include "o4a/core/errors.h"
#include "o4a/core/grid_topology.h"
#include "o4a/core/statistics.h"

namespace o4a::analysis {

MapHoles FindMapHoles(const std::vector<std::uint8_t>& free, const GridGeometry& geometry,
                      double min_hole_area_m2) {
  const int w = geometry.width, h = geometry.height;
  O4A_CHECK(free.size() == static_cast<std::size_t>(w) * h, "mask size differs from the geometry");
  MapHoles out;
  out.geometry = geometry;
  out.label.assign(free.size(), -1);
  std::vector<std::uint8_t> blocked(free.size());
  for (std::size_t i = 0; i < free.size(); ++i) blocked[i] = free[i] ? 0 : 1;
  // Free space 8-connected, obstacles 4-connected: the pairing where b1 counts enclosed obstacles.
  const ComponentLabels obstacles = LabelComponents(blocked, w, h, 4);
  std::vector<char> touches_border(obstacles.sizes.size(), 0);
  for (int x = 0; x < w; ++x)
    for (int y : {0, h - 1})
      if (obstacles.label[geometry.Index(x, y)] >= 0)
        touches_border[obstacles.label[geometry.Index(x, y)]] = 1;
  for (int y = 0; y < h; ++y)
    for (int x : {0, w - 1})
      if (obstacles.label[geometry.Index(x, y)] >= 0)
        touches_border[obstacles.label[geometry.Index(x, y)]] = 1;
  std::vector<double> sx(obstacles.sizes.size(), 0), sy(obstacles.sizes.size(), 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int l = obstacles.label[geometry.Index(x, y)];
      if (l < 0) continue;
      const Point2 c = geometry.CellCenter(x, y);
      sx[l] += c.x;
      sy[l] += c.y;
    }
  std::vector<int> keep(obstacles.sizes.size(), -1);
  std::vector<std::size_t> order;
  for (std::size_t l = 0; l < obstacles.sizes.size(); ++l)
    if (!touches_border[l] && obstacles.sizes[l] * geometry.CellArea() >= min_hole_area_m2)
      order.push_back(l);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return obstacles.sizes[a] > obstacles.sizes[b]; });
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t l = order[k];
    keep[l] = static_cast<int>(k);
    const double n = static_cast<double>(obstacles.sizes[l]);
    out.holes.push_back({static_cast<int>(k), n * geometry.CellArea(), sx[l] / n, sy[l] / n});
  }
  for (std::size_t i = 0; i < free.size(); ++i)
    if (obstacles.label[i] >= 0) out.label[i] = keep[obstacles.label[i]];
  const ComponentLabels regions = LabelComponents(free, w, h, 8);
  out.free_components = static_cast<int>(regions.sizes.size());
  return out;
}

bool TopologyCheckOptions::IsValid(std::string* why) const {
  if (min_persistence_fraction <= 0 || scale_factor <= 0 || match_radius_m < 0) {
    if (why) *why = "min_persistence_fraction and scale_factor must be positive, match_radius_m ≥ 0";
    return false;
  }
  return true;
}

std::string TopologyCheck::BriefReport() const {
  std::ostringstream s;
  s.precision(3);
  s << "topology " << (pass ? "PASS" : "FAIL") << ": expected b0 = " << expected_b0
    << ", b1 = " << expected_b1 << "; found b0 = " << found_b0 << ", b1 = " << found_b1
    << " (bars persisting >= " << min_persistence << " m), " << matched_obstacles << " of " << expected_b1
    << " obstacles matched; at alpha " << alpha_scale << " m b0 = " << b0_at_scale
    << ", b1 = " << b1_at_scale;
  return s.str();
}

TopologyCheck CheckTopology(const MapHoles& map, const PointTable& aligned, const PersistenceDiagram& diagram,
                            const TopologyCheckOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("topology options", "", why);
  if (aligned.cols != 2 || aligned.rows < 3)
    throw InputError("topology check", "", "needs ≥ 3 aligned 2-D points");
  TopologyCheck out;
  out.expected_b0 = 1;
  out.expected_b1 = static_cast<int>(map.holes.size());
  const GridGeometry& g = map.geometry;
  const double diameter = std::hypot(g.width * g.resolution, g.height * g.resolution);
  out.min_persistence = options.min_persistence_fraction * diameter;
  // Sampling spacing: the median distance to the nearest other point.
  const NeighborGraph nn = BuildKnnGraph(aligned, 1);
  std::vector<double> spacing(static_cast<std::size_t>(nn.num_nodes), 0.0);
  for (std::int32_t u = 0; u < nn.num_nodes; ++u) {
    double best = std::numeric_limits<double>::infinity();
    for (std::int64_t k = nn.offsets[u]; k < nn.offsets[u + 1]; ++k)
      best = std::min<double>(best, nn.weights[k]);
    spacing[u] = best;
  }
  out.alpha_scale = std::max(options.scale_factor * Quantile(spacing, 0.5), diagram.alpha_connected_95);
  for (const auto& bar : diagram.bars) {
    if (bar.Persistence() < out.min_persistence) continue;
    if (bar.dim == 0)
      ++out.found_b0;
    else
      out.alpha_scale = std::max(out.alpha_scale, bar.birth);
  }
  out.b0_at_scale = diagram.BettiAt(0, out.alpha_scale);
  out.b1_at_scale = diagram.BettiAt(1, out.alpha_scale);
  std::set<int> matched;
  for (const auto& bar : diagram.Holes()) {
    if (bar.Persistence() < out.min_persistence) continue;
    HoleMatch m;
    m.bar = bar;
    m.map_x = bar.x;
    m.map_y = bar.y;
    ++out.found_b1;
    int cx, cy;
    g.ToCell({bar.x, bar.y}, &cx, &cy);
    const int reach = static_cast<int>(std::ceil(options.match_radius_m / g.resolution));
    double best = std::numeric_limits<double>::infinity();
    for (int y = cy - reach; y <= cy + reach; ++y)
      for (int x = cx - reach; x <= cx + reach; ++x) {
        if (!g.Contains(x, y)) continue;
        const int l = map.label[g.Index(x, y)];
        if (l < 0) continue;
        const double d = (x == cx && y == cy) ? 0.0 : std::hypot(x - cx, y - cy) * g.resolution;
        if (d <= options.match_radius_m && d < best) {
          best = d;
          m.matched_hole = l;
        }
      }
    m.distance_m = m.matched_hole >= 0 ? best : 0.0;
    if (m.matched_hole >= 0) matched.insert(m.matched_hole);
    out.holes.push_back(m);
  }
  out.matched_obstacles = static_cast<int>(matched.size());
  out.pass = out.found_b0 == out.expected_b0 && out.found_b1 == out.expected_b1 &&
             out.matched_obstacles == out.expected_b1;
  return out;
}

}  // namespace o4a::analysis
