#include "o4a/ros/conversions.h"

#include <cmath>
#include <cstring>
#include <opencv2/imgproc.hpp>

namespace o4a::ros1 {
namespace {

// Channels and the byte offsets of R, G, B within a pixel; false for an unknown encoding.
bool Layout(const std::string& encoding, int* channels, int rgb[3]) {
  const auto set = [&](int c, int r, int g, int b) {
    *channels = c, rgb[0] = r, rgb[1] = g, rgb[2] = b;
    return true;
  };
  if (encoding == "rgb8") return set(3, 0, 1, 2);
  if (encoding == "bgr8") return set(3, 2, 1, 0);
  if (encoding == "rgba8") return set(4, 0, 1, 2);
  if (encoding == "bgra8") return set(4, 2, 1, 0);
  if (encoding == "mono8") return set(1, 0, 0, 0);
  return false;
}

}  // namespace

bool FromRosImage(const sensor_msgs::Image& msg, int width, int height, Image* out, std::string* why) {
  int channels = 0, rgb[3];
  if (!Layout(msg.encoding, &channels, rgb)) {
    if (why) *why = "unsupported encoding '" + msg.encoding + "' (rgb8, bgr8, rgba8, bgra8, mono8)";
    return false;
  }
  const size_t w = msg.width, h = msg.height;
  if (w == 0 || h == 0 || msg.step < w * channels || msg.data.size() < h * msg.step) {
    if (why)
      *why = "image " + std::to_string(w) + "x" + std::to_string(h) + " step " + std::to_string(msg.step) +
             " holds " + std::to_string(msg.data.size()) + " bytes";
    return false;
  }
  Image full(static_cast<int>(w), static_cast<int>(h));
  for (size_t v = 0; v < h; ++v) {
    const std::uint8_t* row = msg.data.data() + v * msg.step;
    for (size_t u = 0; u < w; ++u)
      for (int c = 0; c < 3; ++c) full.pixel(u, v)[c] = row[u * channels + rgb[c]];
  }
  if (width <= 0 || height <= 0 || (width == full.width && height == full.height)) {
    *out = std::move(full);
    return true;
  }
  const cv::Mat src(full.height, full.width, CV_8UC3, full.rgb.data());
  Image resized(width, height);
  cv::Mat dst(height, width, CV_8UC3, resized.rgb.data());
  cv::resize(src, dst, dst.size(), 0, 0, cv::INTER_AREA);
  *out = std::move(resized);
  return true;
}

sensor_msgs::Image ToRosImage(const Image& image, const std_msgs::Header& header) {
  sensor_msgs::Image msg;
  msg.header = header;
  msg.width = image.width;
  msg.height = image.height;
  msg.encoding = "rgb8";
  msg.is_bigendian = 0;
  msg.step = image.width * 3;
  msg.data = image.rgb;
  return msg;
}

LaserScan FromRosScan(const sensor_msgs::LaserScan& msg) {
  LaserScan scan;
  scan.angle_min = msg.angle_min;
  scan.angle_increment = msg.angle_increment;
  scan.range_max = msg.range_max;
  scan.ranges.resize(msg.ranges.size());
  for (size_t i = 0; i < msg.ranges.size(); ++i) {
    const float r = msg.ranges[i];
    const bool valid = std::isfinite(r) && r >= msg.range_min && r <= msg.range_max;
    scan.ranges[i] = valid ? r : msg.range_max;
  }
  return scan;
}

sensor_msgs::LaserScan ToRosScan(const LaserScan& scan, const std_msgs::Header& header) {
  sensor_msgs::LaserScan msg;
  msg.header = header;
  msg.angle_min = scan.angle_min;
  msg.angle_increment = scan.angle_increment;
  msg.angle_max = scan.angle_min + scan.angle_increment * std::max<int>(0, scan.ranges.size() - 1);
  msg.range_min = 0.0f;
  msg.range_max = scan.range_max;
  msg.ranges = scan.ranges;
  return msg;
}

o4a_ros::NavigateToImageFeedback ToFeedback(const nav::Decision& decision, int steps) {
  o4a_ros::NavigateToImageFeedback f;
  f.goal_distance = decision.goal_distance;
  f.action = static_cast<std::uint8_t>(decision.action);
  f.action_name = std::string(ActionName(decision.action));
  for (const auto& c : decision.candidates) {
    f.candidate_actions.push_back(static_cast<std::uint8_t>(c.action));
    f.candidate_potentials.push_back(c.total);
    f.candidate_attractor.push_back(c.attractor);
    f.candidate_repulsor.push_back(c.repulsor);
  }
  f.steps = steps;
  f.why = decision.why;
  return f;
}

}  // namespace o4a::ros1
