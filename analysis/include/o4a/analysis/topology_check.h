#pragma once
// The topology check of a learned 2-D embedding against the map: the map's free space gives
// the expected holes (obstacles enclosed by free space, above a minimum area); the alpha
// persistence of the embedding (aligned to the map, so in metres) gives the found holes;
// each significant found hole is matched to the obstacle it sits in, and a verdict is drawn.
#include <cstdint>
#include <string>
#include <vector>

#include "o4a/analysis/alpha_persistence.h"
#include "o4a/core/grid_geometry.h"
#include "o4a/core/point_table.h"

namespace o4a::analysis {

struct MapHole {
  int id = 0;
  double area_m2 = 0.0;
  double cx = 0.0, cy = 0.0;  // centroid, map frame
};

struct MapHoles {
  GridGeometry geometry;
  std::vector<std::int32_t> label;  // per cell: hole id, or -1
  std::vector<MapHole> holes;       // largest first
  int free_components = 0;
};

// `free` is 1 where the agent can be (the navigable space), per cell of `geometry`.
MapHoles FindMapHoles(const std::vector<std::uint8_t>& free, const GridGeometry& geometry,
                      double min_hole_area_m2);

struct TopologyCheckOptions {
  double min_persistence_fraction = 0.03;  // significant hole: persistence ≥ this × map diameter
  // The verdict counts significant bars (persistence ≥ the threshold). For reading the shape at
  // one scale, Betti numbers are also given at alpha = max(scale_factor × median NN spacing,
  // the radius where 95 % of the points are connected, the latest birth of a significant hole).
  double scale_factor = 3.0;
  double match_radius_m = 1.0;  // a hole centre this close to an obstacle matches it
  bool IsValid(std::string* why) const;
};

struct HoleMatch {
  PersistenceBar bar;
  double map_x = 0.0, map_y = 0.0;  // hole centre in the map frame
  int matched_hole = -1;            // MapHole id, -1 when it sits in no obstacle
  double distance_m = 0.0;          // from the centre to that obstacle (0 inside)
};

struct TopologyCheck {
  int expected_b0 = 1;
  int expected_b1 = 0;
  double min_persistence = 0.0;          // the significance threshold used (alpha radius, metres)
  int found_b0 = 0;                      // significant components (the essential one included)
  int found_b1 = 0;                      // significant holes
  double alpha_scale = 0.0;              // one scale to read the shape at ...
  int b0_at_scale = 0, b1_at_scale = 0;  // ... and all bars alive there
  std::vector<HoleMatch> holes;          // significant holes, longest first
  int matched_obstacles = 0;             // distinct map holes matched
  bool pass = false;
  std::string BriefReport() const;
};

// `aligned` are the learned points in map coordinates (metres), `diagram` their persistence.
TopologyCheck CheckTopology(const MapHoles& map, const PointTable& aligned, const PersistenceDiagram& diagram,
                            const TopologyCheckOptions& options);

}  // namespace o4a::analysis
