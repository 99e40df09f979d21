#include "frame_store.h"

#include <cstring>

#include "backbone.h"
#include "embedding_rows.h"
#include "o4a/core/errors.h"

namespace o4a::learn {

torch::Tensor CameraImages(const FrameStore& store, const std::vector<std::int64_t>& idx, int camera) {
  return ImagesToTensor(store.images.index_select(0, RowIndex(idx)).select(1, camera));
}

FrameStore LoadFrames(const DatasetReader& data, int width, int height) {
  FrameStore s;
  static_cast<Chains&>(s) = LoadChains(data);
  s.width = width;
  s.height = height;
  s.images = torch::empty({s.size(), 2, height, width, 3}, torch::kUInt8);
  const std::int64_t frame = static_cast<std::int64_t>(height) * width * 3;
  std::vector<std::uint8_t> front, back;
  for (int e = 0; e < static_cast<int>(data.environments().size()); ++e) {
    const auto& info = data.environments()[e];
    if (info.image_width != width || info.image_height != height)
      throw InputError(data.path(), "/envs/" + info.name,
                       "images are " + std::to_string(info.image_width) + "x" +
                           std::to_string(info.image_height) + " but the model expects " +
                           std::to_string(width) + "x" + std::to_string(height) +
                           " (set sim.image_width/height or collect at that size)");
    const std::int64_t offset = s.env_offsets[e], count = data.NumFrames(e);
    // Read in blocks to bound the temporary buffers.
    const std::int64_t block = 1024;
    auto* dst = s.images.data_ptr<std::uint8_t>();
    for (std::int64_t b = 0; b < count; b += block) {
      const std::int64_t m = std::min(block, count - b);
      front.resize(static_cast<size_t>(m * frame));
      back.resize(static_cast<size_t>(m * frame));
      data.ReadFrames(e, b, m, front.data(), back.data());
      for (std::int64_t k = 0; k < m; ++k) {
        std::uint8_t* out = dst + (offset + b + k) * 2 * frame;
        std::memcpy(out, front.data() + k * frame, static_cast<size_t>(frame));
        std::memcpy(out + frame, back.data() + k * frame, static_cast<size_t>(frame));
      }
    }
  }
  return s;
}

}  // namespace o4a::learn
