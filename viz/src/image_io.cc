#include "o4a/viz/image_io.h"

#include <algorithm>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "o4a/core/atomic_write.h"
#include "o4a/core/errors.h"

namespace o4a::viz {

void WritePng(const Image& image, const std::string& path) {
  cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  // Encoded in memory so the file can go through a temp name (imwrite picks the format by
  // the name's extension, and would throw on one it does not know).
  const std::string ext = std::filesystem::path(path).extension().string();
  std::vector<std::uint8_t> encoded;
  bool ok = false;
  try {
    ok = !ext.empty() && cv::imencode(ext, bgr, encoded);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok) throw InputError(path, "", "OpenCV cannot write an image named '" + ext + "' (use .png)");
  WriteFileAtomically(path, std::string(encoded.begin(), encoded.end()));
}

Image HStack(const std::vector<Image>& images, int gap, int gap_grey) {
  int width = 0, height = 0;
  for (const auto& im : images) {
    width += im.width;
    height = std::max(height, im.height);
  }
  width += gap * std::max(0, static_cast<int>(images.size()) - 1);
  Image out(width, height);
  std::fill(out.rgb.begin(), out.rgb.end(), static_cast<std::uint8_t>(gap_grey));
  int x0 = 0;
  for (const auto& im : images) {
    for (int v = 0; v < im.height; ++v)
      std::copy(im.pixel(0, v), im.pixel(0, v) + 3 * im.width, out.pixel(x0, v));
    x0 += im.width + gap;
  }
  return out;
}

Image Upscale(const Image& image, int factor) {
  if (factor <= 1) return image;
  Image out(image.width * factor, image.height * factor);
  for (int v = 0; v < out.height; ++v)
    for (int u = 0; u < out.width; ++u)
      std::copy(image.pixel(u / factor, v / factor), image.pixel(u / factor, v / factor) + 3,
                out.pixel(u, v));
  return out;
}

}  // namespace o4a::viz
