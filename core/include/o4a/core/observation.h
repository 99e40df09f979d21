#pragma once
// What the robot senses: two RGB views and a front laser scan.
#include <cstdint>
#include <vector>

namespace o4a {

// Interleaved 8-bit RGB, row-major, row 0 at the top.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgb(static_cast<size_t>(w) * h * 3, 0) {}
  std::uint8_t* pixel(int u, int v) { return &rgb[(static_cast<size_t>(v) * width + u) * 3]; }
  const std::uint8_t* pixel(int u, int v) const { return &rgb[(static_cast<size_t>(v) * width + u) * 3]; }
};

// Planar scan in the robot frame: beam k points at angle_min + k * angle_increment
// (radians, 0 straight ahead, positive to the left). Ranges beyond range_max are
// reported as range_max (no return).
struct LaserScan {
  double angle_min = 0.0;
  double angle_increment = 0.0;
  double range_max = 0.0;
  std::vector<float> ranges;
};

struct Observation {
  Image front;
  Image back;
  LaserScan scan;
};

}  // namespace o4a
