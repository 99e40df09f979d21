#pragma once
// A 2-D plot with axes, ticks, title and legend: scatter plots (PCA of g(x), Isomap), line
// plots (learning curves), the persistence diagram and bar charts (how navigation episodes end).
#include <string>
#include <vector>

#include "o4a/core/observation.h"
#include "o4a/viz/map_figure.h"

namespace o4a::viz {

struct PlotPoint {
  double x = 0, y = 0;
  Rgb colour;
  int radius = 2;
};
struct PlotSeries {  // a polyline in data coordinates
  std::vector<double> x, y;
  Rgb colour;
  int thickness = 1;
  bool dashed = false;
};

struct PlotBar {  // a filled rectangle from (x - half_width, y0) to (x + half_width, y1) in data coordinates
  double x = 0, y0 = 0, y1 = 0, half_width = 0.35;
  Rgb colour;
};

struct PlotInput {
  std::string title;
  std::vector<std::string> notes;
  std::string x_label, y_label;
  std::vector<PlotPoint> points;
  std::vector<PlotSeries> series;
  std::vector<PlotBar> bars;
  std::vector<std::string> x_categories;  // when set: the x ticks are 0, 1, … labelled with these
  std::vector<LegendEntry> legend;
  bool equal_aspect = false;  // one data unit is as long on both axes (maps, embeddings)
  bool log_y = false;
  int width_px = 640, height_px = 480;  // of the plotting area
};

Image RenderPlot(const PlotInput& input);

}  // namespace o4a::viz
