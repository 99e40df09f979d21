#include "o4a/ros/decision_image.h"

#include <algorithm>
#include <cmath>

namespace o4a::ros1 {
namespace {

void Blit(const Image& src, int x0, int y0, int tile, Image* dst) {
  if (src.width <= 0 || src.height <= 0) return;
  for (int v = 0; v < tile; ++v)
    for (int u = 0; u < tile; ++u) {
      const std::uint8_t* p = src.pixel(u * src.width / tile, v * src.height / tile);
      std::copy(p, p + 3, dst->pixel(x0 + u, y0 + v));
    }
}

void Fill(int x0, int y0, int w, int h, const std::uint8_t rgb[3], Image* dst) {
  for (int v = std::max(0, y0); v < std::min(dst->height, y0 + h); ++v)
    for (int u = std::max(0, x0); u < std::min(dst->width, x0 + w); ++u)
      std::copy(rgb, rgb + 3, dst->pixel(u, v));
}

}  // namespace

Image RenderDecision(const Image& front, const Image& back, const Image& goal_front, const Image& goal_back,
                     const nav::Decision& decision, int tile) {
  Image out(3 * tile, 2 * tile);
  Blit(front, 0, 0, tile, &out);
  Blit(back, tile, 0, tile, &out);
  Blit(goal_front, 0, tile, tile, &out);
  Blit(goal_back, tile, tile, tile, &out);
  const auto& c = decision.candidates;
  if (c.empty()) return out;
  double top = 0.0;
  for (const auto& s : c)
    if (std::isfinite(s.total)) top = std::max(top, std::abs(s.total));
  const std::uint8_t chosen[3] = {40, 200, 60}, other[3] = {150, 150, 150}, masked[3] = {210, 40, 40};
  const int bar_w = tile / static_cast<int>(c.size()), full = 2 * tile - 4;
  for (size_t k = 0; k < c.size(); ++k) {
    const bool finite = std::isfinite(c[k].total) && !c[k].collides;
    const int h = !finite   ? full
                  : top > 0 ? static_cast<int>(std::lround(full * std::abs(c[k].total) / top))
                            : 1;
    const std::uint8_t* colour = !finite ? masked : c[k].action == decision.action ? chosen : other;
    Fill(2 * tile + static_cast<int>(k) * bar_w + 1, 2 * tile - std::max(1, h), bar_w - 2, std::max(1, h),
         colour, &out);
  }
  return out;
}

}  // namespace o4a::ros1
