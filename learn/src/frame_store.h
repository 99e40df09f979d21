#pragma once
// Every frame of a dataset in memory as one uint8 tensor [N, 2, H, W, 3] (front, back),
// with the actions and trajectory boundaries: images and actions only — no pose.
#include <torch/torch.h>

#include <cstdint>
#include <vector>

#include "chains.h"

namespace o4a::learn {

struct FrameStore : Chains {
  torch::Tensor images;  // uint8 [N, 2, H, W, 3]
  int height = 0, width = 0;
};

// The float images [B, 3, H, W] of one camera (0 front, 1 back) of frames `idx`.
torch::Tensor CameraImages(const FrameStore& store, const std::vector<std::int64_t>& idx, int camera);

// Reads a dataset whose image size matches (width, height); InputError otherwise.
FrameStore LoadFrames(const DatasetReader& data, int width, int height);

}  // namespace o4a::learn
