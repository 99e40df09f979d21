#pragma once
// The "what was kept" picture of a map (o4a maps show): navigable space, free space the
// agent cannot reach or fit in, walls, unknown, and the holes, with a scale bar and legend.
#include <cstdint>
#include <string>
#include <vector>

#include "o4a/core/grid_geometry.h"
#include "o4a/core/observation.h"

namespace o4a::viz {

enum class MapLayer : std::uint8_t {
  kNavigable = 0,   // the largest region where the agent fits
  kUnreachable,     // the agent fits, but in a region that was dropped
  kTooNarrow,       // free, closer to a wall than the agent radius
  kOccupied,
  kUnknown,
  kHole,            // an obstacle enclosed by the navigable space
};

struct MapFigureInput {
  GridGeometry geometry;
  std::vector<MapLayer> layer;  // per cell
  std::string title;
  std::vector<std::string> notes;  // lines printed under the title
};

Image RenderMapFigure(const MapFigureInput& input, int max_side_px = 900);

}  // namespace o4a::viz
