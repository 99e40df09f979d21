#pragma once
// PNG output and simple compositions of o4a::Image (OpenCV stays inside viz/src).
#include <string>
#include <vector>

#include "o4a/core/observation.h"

namespace o4a::viz {

void WritePng(const Image& image, const std::string& path);  // InputError when unwritable
// Images side by side (equal heights), separated by `gap` pixels of `gap_grey`.
Image HStack(const std::vector<Image>& images, int gap = 2, int gap_grey = 255);
// Nearest-neighbour enlargement, so a 64x64 view stays crisp when inspected.
Image Upscale(const Image& image, int factor);

}  // namespace o4a::viz
