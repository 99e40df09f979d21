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
MapHoles FindMapHoles(const std::vector<std::uint8_t>& free, const GridGeometry& geometry, double min_hole_area_m2);

struct TopologyCheckOptions {
  double min_persistence_fraction = 0.03;  // significant hole: persistence ≥ this × map diameter
  double scale_factor = 3.0;               // Betti numbers at alpha = scale_factor × median NN spacing
  double match_radius_m = 1.0;             // a hole centre this close to an obstacle matches it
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
  double alpha_scale = 0.0;        // where b0/b1 below are counted
  double min_persistence = 0.0;    // the significance threshold used (alpha radius, metres)
  int found_b0 = 0;                // components alive at alpha_scale
  int found_b1 = 0;                // significant holes alive at alpha_scale
  std::vector<HoleMatch> holes;    // significant holes, longest first
  int matched_obstacles = 0;       // distinct map holes matched
  bool pass = false;
  std::string BriefReport() const;
};

// `aligned` are the learned points in map coordinates (metres), `diagram` their persistence.
TopologyCheck CheckTopology(const MapHoles& map, const PointTable& aligned, const PersistenceDiagram& diagram,
                            const TopologyCheckOptions& options);

}  // namespace o4a::analysis
