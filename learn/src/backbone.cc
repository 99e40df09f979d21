#include "backbone.h"

namespace o4a::learn {

namespace nn = torch::nn;

torch::Tensor ImagesToTensor(const torch::Tensor& images) {
  return images.permute({0, 3, 1, 2}).to(torch::kFloat32).div(255.0).sub(0.5);
}

namespace {

// Four stride-2 convolutions: 64×64 → 4×4 (Encode pools other sizes to 4×4).
nn::Sequential SmallEncoder(int w) {
  return nn::Sequential(nn::Conv2d(nn::Conv2dOptions(3, w, 5).stride(2).padding(2)), nn::ReLU(),
                        nn::Conv2d(nn::Conv2dOptions(w, 2 * w, 3).stride(2).padding(1)), nn::ReLU(),
                        nn::Conv2d(nn::Conv2dOptions(2 * w, 2 * w, 3).stride(2).padding(1)), nn::ReLU(),
                        nn::Conv2d(nn::Conv2dOptions(2 * w, 2 * w, 3).stride(2).padding(1)), nn::ReLU());
}

struct BasicBlockImpl : nn::Module {
  BasicBlockImpl(int in, int out, int stride) {
    conv1 = register_module("conv1",
                            nn::Conv2d(nn::Conv2dOptions(in, out, 3).stride(stride).padding(1).bias(false)));
    bn1 = register_module("bn1", nn::BatchNorm2d(out));
    conv2 = register_module("conv2", nn::Conv2d(nn::Conv2dOptions(out, out, 3).padding(1).bias(false)));
    bn2 = register_module("bn2", nn::BatchNorm2d(out));
    if (stride != 1 || in != out)
      down = register_module(
          "down", nn::Sequential(nn::Conv2d(nn::Conv2dOptions(in, out, 1).stride(stride).bias(false)),
                                 nn::BatchNorm2d(out)));
  }
  torch::Tensor forward(torch::Tensor x) {
    auto y = torch::relu(bn1(conv1(x)));
    y = bn2(conv2(y));
    return torch::relu(y + (down ? down->forward(x) : x));
  }
  nn::Conv2d conv1{nullptr}, conv2{nullptr};
  nn::BatchNorm2d bn1{nullptr}, bn2{nullptr};
  nn::Sequential down{nullptr};
};
TORCH_MODULE(BasicBlock);

nn::Sequential ResNet18Encoder() {
  nn::Sequential s(nn::Conv2d(nn::Conv2dOptions(3, 64, 7).stride(2).padding(3).bias(false)),
                   nn::BatchNorm2d(64), nn::ReLU(),
                   nn::MaxPool2d(nn::MaxPool2dOptions(3).stride(2).padding(1)));
  int in = 64;
  for (int width : {64, 128, 256, 512}) {
    s->push_back(BasicBlock(in, width, width == 64 ? 1 : 2));
    s->push_back(BasicBlock(width, width, 1));
    in = width;
  }
  s->push_back(nn::AdaptiveAvgPool2d(nn::AdaptiveAvgPool2dOptions({1, 1})));
  s->push_back(nn::Flatten());
  return s;
}

}  // namespace

BackboneNetImpl::BackboneNetImpl(const ModelOptions& o) : feature_dim(o.feature_dim) {
  const bool small = o.encoder == Encoder::kSmall;
  encoder = register_module("encoder", small ? SmallEncoder(o.encoder_width) : ResNet18Encoder());
  encoder_out =
      register_module("encoder_out", nn::Linear(small ? 2 * o.encoder_width * 16 : 512, o.feature_dim));
  // Five Conv1d layers fuse the two cameras' feature vectors (paper §IV-A).
  fusion = register_module(
      "fusion",
      nn::Sequential(nn::Conv1d(nn::Conv1dOptions(2, 16, 3).padding(1)), nn::ReLU(),
                     nn::Conv1d(nn::Conv1dOptions(16, 16, 3).padding(1)), nn::ReLU(),
                     nn::Conv1d(nn::Conv1dOptions(16, 16, 3).padding(1)), nn::ReLU(),
                     nn::Conv1d(nn::Conv1dOptions(16, 16, 3).padding(1)), nn::ReLU(),
                     nn::Conv1d(nn::Conv1dOptions(16, 4, 3).padding(1)), nn::ReLU(), nn::Flatten()));
  out = register_module("out", nn::Linear(4 * o.feature_dim, o.embedding_dim));
}

torch::Tensor BackboneNetImpl::Encode(torch::Tensor images) {
  auto y = encoder->forward(images);
  if (y.dim() == 4) {  // the small encoder's feature map: pooled only when it is not 4×4 already,
    // since the identity pooling's backward pass had cost 3 % of a training step
    if (y.size(2) != 4 || y.size(3) != 4) y = torch::adaptive_avg_pool2d(y, {4, 4});
    y = y.flatten(1);
  }
  return torch::relu(encoder_out(y));
}

torch::Tensor BackboneNetImpl::forward(torch::Tensor front, torch::Tensor back) {
  // Both cameras go through the shared encoder in one batch.
  return ForwardViews(torch::cat({front, back}, 0));
}

torch::Tensor BackboneNetImpl::ForwardViews(torch::Tensor views) {
  const auto b = views.size(0) / 2;
  // Channels-last: oneDNN's convolutions of these few channels run faster on it.
  const auto feats = Encode(views.contiguous(at::MemoryFormat::ChannelsLast));
  const auto pair = torch::stack({feats.slice(0, 0, b), feats.slice(0, b, 2 * b)}, 1);  // [B, 2, F]
  return out(fusion->forward(pair));
}

}  // namespace o4a::learn
