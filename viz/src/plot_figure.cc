#include "o4a/viz/plot_figure.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace o4a::viz {
namespace {

cv::Scalar Bgr(const Rgb& c) { return {double(c.b), double(c.g), double(c.r)}; }

// Tick positions: 1, 2 or 5 × 10^k steps, about five over the range.
std::vector<double> Ticks(double lo, double hi) {
  const double span = hi - lo;
  if (!(span > 0)) return {lo};
  const double raw = span / 5.0, p = std::pow(10.0, std::floor(std::log10(raw)));
  double step = p;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) {
      step = m * p;
      break;
    }
  std::vector<double> out;
  for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9 * span; t += step)
    out.push_back(std::abs(t) < 1e-12 * span ? 0.0 : t);
  return out;
}

}  // namespace

Image RenderPlot(const PlotInput& in) {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  auto extend = [&](double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    if (in.log_y && y <= 0) return;
    const double yy = in.log_y ? std::log10(y) : y;
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, yy);
    y1 = std::max(y1, yy);
  };
  for (const auto& p : in.points) extend(p.x, p.y);
  for (const auto& s : in.series)
    for (std::size_t i = 0; i < s.x.size(); ++i) extend(s.x[i], s.y[i]);
  for (const auto& b : in.bars) {
    extend(b.x - b.half_width, b.y0);
    extend(b.x + b.half_width, b.y1);
  }
  if (!std::isfinite(x0)) x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  if (x1 - x0 <= 0) x0 -= 0.5, x1 += 0.5;
  if (y1 - y0 <= 0) y0 -= 0.5, y1 += 0.5;
  const double padx = 0.04 * (x1 - x0), pady = 0.04 * (y1 - y0);
  x0 -= padx, x1 += padx, y0 -= pady, y1 += pady;
  int w = in.width_px, h = in.height_px;
  if (in.equal_aspect) {  // shrink one side so a unit has the same length on both axes
    const double sx = w / (x1 - x0), sy = h / (y1 - y0);
    if (sx < sy)
      h = std::max(80, static_cast<int>(std::round((y1 - y0) * sx)));
    else
      w = std::max(80, static_cast<int>(std::round((x1 - x0) * sy)));
  }
  const int left = 84, top = 40 + 18 * static_cast<int>(in.notes.size()), right = 20, bottom = 50;
  const int legend_h = 20 * static_cast<int>(in.legend.size()) + (in.legend.empty() ? 0 : 10);
  const int canvas_w = std::max(left + w + right, 520);
  cv::Mat canvas(top + h + bottom + legend_h, canvas_w, CV_8UC3, cv::Scalar(255, 255, 255));
  auto px = [&](double x, double y) {
    const double yy = in.log_y ? std::log10(std::max(y, 1e-300)) : y;
    return cv::Point(static_cast<int>(std::round(left + (x - x0) / (x1 - x0) * w)),
                     static_cast<int>(std::round(top + h - (yy - y0) / (y1 - y0) * h)));
  };
  const cv::Rect area(left, top, w, h);
  cv::Mat plot = canvas(cv::Rect(0, 0, canvas.cols, top + h + 1));
  // Grid and ticks.
  if (in.x_categories.empty()) {
    for (double t : Ticks(x0, x1)) {
      const int x = px(t, in.log_y ? 1.0 : y0).x;
      cv::line(canvas, {x, top}, {x, top + h}, {235, 235, 235}, 1);
      char text[32];
      std::snprintf(text, sizeof text, "%g", t);
      cv::putText(canvas, text, {x - 12, top + h + 16}, cv::FONT_HERSHEY_SIMPLEX, 0.4, {0, 0, 0}, 1,
                  cv::LINE_AA);
    }
  }
  for (std::size_t i = 0; i < in.x_categories.size(); ++i) {
    int baseline = 0;
    const cv::Size size = cv::getTextSize(in.x_categories[i], cv::FONT_HERSHEY_SIMPLEX, 0.4, 1, &baseline);
    const int x = px(static_cast<double>(i), in.log_y ? 1.0 : y0).x;
    cv::putText(canvas, in.x_categories[i], {x - size.width / 2, top + h + 16}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                {0, 0, 0}, 1, cv::LINE_AA);
  }
  for (double t : Ticks(y0, y1)) {
    const int y = static_cast<int>(std::round(top + h - (t - y0) / (y1 - y0) * h));
    cv::line(canvas, {left, y}, {left + w, y}, {235, 235, 235}, 1);
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", in.log_y ? std::pow(10.0, t) : t);
    int baseline = 0;
    const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, 0.4, 1, &baseline);
    cv::putText(canvas, text, {left - 6 - size.width, y + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4, {0, 0, 0}, 1,
                cv::LINE_AA);
  }
  for (const auto& b : in.bars) {
    if (!std::isfinite(b.x) || !std::isfinite(b.y0) || !std::isfinite(b.y1)) continue;
    const cv::Point a = px(b.x - b.half_width, b.y0), c = px(b.x + b.half_width, b.y1);
    cv::rectangle(plot,
                  cv::Rect(cv::Point(std::min(a.x, c.x), std::min(a.y, c.y)),
                           cv::Point(std::max(a.x, c.x), std::max(a.y, c.y))),
                  Bgr(b.colour), cv::FILLED);
  }
  for (const auto& s : in.series)
    for (std::size_t i = 0; i + 1 < s.x.size(); ++i) {
      if (s.dashed && i % 2 == 1) continue;
      if (!std::isfinite(s.y[i]) || !std::isfinite(s.y[i + 1])) continue;
      cv::line(plot, px(s.x[i], s.y[i]), px(s.x[i + 1], s.y[i + 1]), Bgr(s.colour), s.thickness, cv::LINE_AA);
    }
  for (const auto& p : in.points)
    if (std::isfinite(p.x) && std::isfinite(p.y))
      cv::circle(plot, px(p.x, p.y), p.radius, Bgr(p.colour), cv::FILLED, cv::LINE_AA);
  // Clear what spilled outside the axes, then frame them.
  canvas(cv::Rect(0, 0, canvas.cols, top)).setTo(cv::Scalar(255, 255, 255));
  canvas(cv::Rect(left + w + 1, 0, canvas.cols - left - w - 1, top + h + 1)).setTo(cv::Scalar(255, 255, 255));
  cv::rectangle(canvas, area, {0, 0, 0}, 1);
  cv::putText(canvas, in.title, {left, 22}, cv::FONT_HERSHEY_SIMPLEX, 0.6, {0, 0, 0}, 1, cv::LINE_AA);
  for (std::size_t i = 0; i < in.notes.size(); ++i)
    cv::putText(canvas, in.notes[i], {left, 22 + 18 * static_cast<int>(i + 1)}, cv::FONT_HERSHEY_SIMPLEX,
                0.45, {60, 60, 60}, 1, cv::LINE_AA);
  cv::putText(canvas, in.x_label, {left + w / 2 - 4 * static_cast<int>(in.x_label.size()), top + h + 36},
              cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0}, 1, cv::LINE_AA);
  if (!in.y_label.empty()) {
    cv::Mat label(20, 8 * static_cast<int>(in.y_label.size()) + 10, CV_8UC3, cv::Scalar(255, 255, 255)),
        rotated;
    cv::putText(label, in.y_label, {2, 15}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0}, 1, cv::LINE_AA);
    cv::rotate(label, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
    const int y = std::max(0, top + h / 2 - rotated.rows / 2);
    const int rows = std::min(rotated.rows, canvas.rows - y);
    rotated(cv::Rect(0, 0, rotated.cols, rows)).copyTo(canvas(cv::Rect(2, y, rotated.cols, rows)));
  }
  int y = top + h + bottom;
  for (const auto& e : in.legend) {
    cv::rectangle(canvas, cv::Rect(left, y - 10, 14, 14), Bgr(e.colour), cv::FILLED);
    cv::putText(canvas, e.text, {left + 22, y + 2}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0}, 1,
                cv::LINE_AA);
    y += 20;
  }
  cv::Mat rgb;
  cv::cvtColor(canvas, rgb, cv::COLOR_BGR2RGB);
  Image out(rgb.cols, rgb.rows);
  for (int v = 0; v < rgb.rows; ++v)
    std::copy(rgb.ptr<std::uint8_t>(v), rgb.ptr<std::uint8_t>(v) + 3 * rgb.cols, out.pixel(0, v));
  return out;
}

}  // namespace o4a::viz
