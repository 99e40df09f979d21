#pragma once
// The "what was kept" picture of a map (o4a maps show): navigable space, free space the
// agent cannot reach or fit in, walls, unknown, and the holes, with a scale bar and legend.
#include <cstdint>
#include <string>
#include <vector>

#include "o4a/core/grid_geometry.h"
#include "o4a/core/observation.h"
#include "o4a/core/pose.h"

namespace o4a::viz {

enum class MapLayer : std::uint8_t {
  kNavigable = 0,  // the largest region where the agent fits
  kUnreachable,    // the agent fits, but in a region that was dropped
  kTooNarrow,      // free, closer to a wall than the agent radius
  kOccupied,
  kUnknown,
  kHole,  // an obstacle enclosed by the navigable space
};

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

// Drawn over the map in world coordinates (metres): graph edges, nodes, paths, markers.
struct MapLine {
  Point2 a, b;
  Rgb colour;
  int thickness = 1;
};
struct MapDot {
  Point2 p;
  Rgb colour;
  int radius = 2;  // pixels
};
struct MapRect {  // a filled square (heatmap cell)
  Point2 center;
  double size_m = 0.25;
  Rgb colour;
};
struct LegendEntry {
  std::string text;
  Rgb colour;
};

struct MapFigureInput {
  GridGeometry geometry;
  std::vector<MapLayer> layer;  // per cell
  std::string title;
  std::vector<std::string> notes;  // lines printed under the title
  std::vector<MapRect> rects;      // drawn first (heatmaps)
  std::vector<MapLine> lines;      // drawn in order, then the dots
  std::vector<MapDot> dots;
  std::vector<LegendEntry> legend;  // entries for the overlays, after the layers'
  bool layer_legend = true;
};

Image RenderMapFigure(const MapFigureInput& input, int max_side_px = 900);

}  // namespace o4a::viz
