#include "o4a/viz/colormap.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace o4a::viz {
namespace {

const cv::Mat& TurboLut() {
  static const cv::Mat lut = [] {
    cv::Mat ramp(1, 256, CV_8UC1), out;
    for (int i = 0; i < 256; ++i) ramp.at<std::uint8_t>(0, i) = static_cast<std::uint8_t>(i);
    cv::applyColorMap(ramp, out, cv::COLORMAP_TURBO);
    return out;
  }();
  return lut;
}

}  // namespace

Rgb Turbo(double t) {
  const int i = std::clamp(static_cast<int>(t * 255.0 + 0.5), 0, 255);
  const cv::Vec3b bgr = TurboLut().at<cv::Vec3b>(0, i);
  return {bgr[2], bgr[1], bgr[0]};
}

std::vector<Rgb> TurboColours(const std::vector<double>& values) {
  std::vector<Rgb> out;
  if (values.empty()) return out;
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  const double span = *hi - *lo > 0 ? *hi - *lo : 1.0;
  out.reserve(values.size());
  for (double v : values) out.push_back(Turbo((v - *lo) / span));
  return out;
}

}  // namespace o4a::viz
