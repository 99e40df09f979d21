#include "o4a/viz/map_figure.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "o4a/core/errors.h"

namespace o4a::viz {

namespace {

cv::Scalar Colour(MapLayer l) {  // BGR
  switch (l) {
    case MapLayer::kNavigable:
      return {250, 250, 250};
    case MapLayer::kUnreachable:
      return {235, 200, 160};
    case MapLayer::kTooNarrow:
      return {200, 215, 200};
    case MapLayer::kOccupied:
      return {40, 40, 40};
    case MapLayer::kUnknown:
      return {150, 150, 150};
    case MapLayer::kHole:
      return {60, 120, 230};
  }
  return {0, 0, 0};
}

const char* Label(MapLayer l) {
  switch (l) {
    case MapLayer::kNavigable:
      return "navigable (kept)";
    case MapLayer::kUnreachable:
      return "free, unreachable region";
    case MapLayer::kTooNarrow:
      return "free, narrower than the agent";
    case MapLayer::kOccupied:
      return "occupied";
    case MapLayer::kUnknown:
      return "unknown (wall)";
    case MapLayer::kHole:
      return "hole (obstacle inside free space)";
  }
  return "";
}

// A "nice" scale-bar length (1, 2 or 5 × 10^k metres) near a fifth of the map width.
double NiceLength(double metres) {
  const double target = metres / 5.0;
  const double p = std::pow(10.0, std::floor(std::log10(target)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * p <= target) return m * p;
  return p;
}

}  // namespace

Image RenderMapFigure(const MapFigureInput& in, int max_side_px) {
  const GridGeometry& g = in.geometry;
  O4A_CHECK(in.layer.size() == static_cast<size_t>(g.width) * g.height, "layer size");
  const double scale =
      std::max(1.0, std::floor(max_side_px / static_cast<double>(std::max(g.width, g.height))));
  const double s =
      std::min(scale, std::max(1.0, max_side_px / static_cast<double>(std::max(g.width, g.height))));
  const int map_w = static_cast<int>(std::round(g.width * s)),
            map_h = static_cast<int>(std::round(g.height * s));
  const int margin = 20, header = 30 + 18 * static_cast<int>(in.notes.size());
  const int legend = (6 + static_cast<int>(in.legend.size())) * 20 + 50;
  const int canvas_w = std::max(map_w + 2 * margin, 520);
  cv::Mat canvas(header + map_h + legend, canvas_w, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::Mat grid(g.height, g.width, CV_8UC3);
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx) {
      const cv::Scalar c = Colour(in.layer[g.Index(cx, cy)]);
      grid.at<cv::Vec3b>(g.height - 1 - cy, cx) = cv::Vec3b(c[0], c[1], c[2]);
    }
  cv::Mat big;
  cv::resize(grid, big, cv::Size(map_w, map_h), 0, 0, cv::INTER_NEAREST);
  big.copyTo(canvas(cv::Rect(margin, header, map_w, map_h)));
  auto to_px = [&](const Point2& p) {
    return cv::Point(static_cast<int>(std::round(margin + (p.x - g.origin.x) / g.resolution * s)),
                     static_cast<int>(std::round(header + map_h - (p.y - g.origin.y) / g.resolution * s)));
  };
  cv::Mat map_area = canvas(cv::Rect(0, 0, canvas.cols, header + map_h));
  for (const auto& r : in.rects) {
    const double h = 0.5 * r.size_m;
    cv::rectangle(map_area, to_px({r.center.x - h, r.center.y + h}), to_px({r.center.x + h, r.center.y - h}),
                  {double(r.colour.b), double(r.colour.g), double(r.colour.r)}, cv::FILLED);
  }
  for (const auto& l : in.lines)
    cv::line(map_area, to_px(l.a), to_px(l.b), {double(l.colour.b), double(l.colour.g), double(l.colour.r)},
             l.thickness, cv::LINE_AA);
  for (const auto& d : in.dots)
    cv::circle(map_area, to_px(d.p), d.radius, {double(d.colour.b), double(d.colour.g), double(d.colour.r)},
               cv::FILLED, cv::LINE_AA);
  cv::rectangle(canvas, cv::Rect(margin - 1, header - 1, map_w + 2, map_h + 2), {0, 0, 0}, 1);
  cv::putText(canvas, in.title, {margin, 22}, cv::FONT_HERSHEY_SIMPLEX, 0.6, {0, 0, 0}, 1, cv::LINE_AA);
  for (size_t i = 0; i < in.notes.size(); ++i)
    cv::putText(canvas, in.notes[i], {margin, 22 + 18 * static_cast<int>(i + 1)}, cv::FONT_HERSHEY_SIMPLEX,
                0.45, {60, 60, 60}, 1, cv::LINE_AA);
  // Scale bar under the map.
  const double width_m = g.width * g.resolution;
  const double bar_m = NiceLength(width_m);
  const int bar_px = static_cast<int>(std::round(bar_m / g.resolution * s));
  const int y_bar = header + map_h + 16;
  cv::rectangle(canvas, cv::Rect(margin, y_bar, bar_px, 6), {0, 0, 0}, cv::FILLED);
  char text[64];
  std::snprintf(text, sizeof text, "%g m", bar_m);
  cv::putText(canvas, text, {margin + bar_px + 8, y_bar + 7}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0}, 1,
              cv::LINE_AA);
  // Legend: only the layers present.
  int y = y_bar + 28;
  for (int l = 0; in.layer_legend && l <= static_cast<int>(MapLayer::kHole); ++l) {
    const auto layer = static_cast<MapLayer>(l);
    if (std::find(in.layer.begin(), in.layer.end(), layer) == in.layer.end()) continue;
    cv::rectangle(canvas, cv::Rect(margin, y - 10, 14, 14), Colour(layer), cv::FILLED);
    cv::rectangle(canvas, cv::Rect(margin, y - 10, 14, 14), {0, 0, 0}, 1);
    cv::putText(canvas, Label(layer), {margin + 22, y + 2}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0}, 1,
                cv::LINE_AA);
    y += 20;
  }
  for (const auto& e : in.legend) {
    const cv::Scalar c(e.colour.b, e.colour.g, e.colour.r);
    cv::rectangle(canvas, cv::Rect(margin, y - 10, 14, 14), c, cv::FILLED);
    cv::putText(canvas, e.text, {margin + 22, y + 2}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0}, 1,
                cv::LINE_AA);
    y += 20;
  }
  cv::Mat rgb;
  cv::cvtColor(canvas(cv::Rect(0, 0, canvas.cols, std::min(canvas.rows, y + 6))), rgb, cv::COLOR_BGR2RGB);
  Image out(rgb.cols, rgb.rows);
  for (int v = 0; v < rgb.rows; ++v)
    std::copy(rgb.ptr<std::uint8_t>(v), rgb.ptr<std::uint8_t>(v) + 3 * rgb.cols, out.pixel(0, v));
  return out;
}

}  // namespace o4a::viz
