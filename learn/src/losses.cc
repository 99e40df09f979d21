#include "losses.h"

namespace o4a::learn {

torch::Tensor ContrastiveLoss(const torch::Tensor& anchors, const torch::Tensor& positives,
                              const torch::Tensor& negative_mask, float margin_pos, float margin_neg) {
  const auto pos_term = (margin_pos - (anchors - positives).norm(2, 1)).pow(2).mean();
  const auto dist = torch::cdist(anchors, positives);
  const auto neg_term =
      (torch::relu(margin_neg - dist).pow(2) * negative_mask).sum() / negative_mask.sum().clamp_min(1.0);
  return pos_term + neg_term;
}

torch::Tensor RankingLoss(const torch::Tensor& d_near, const torch::Tensor& d_far, float margin) {
  return torch::relu(d_near - d_far + margin).pow(2).mean();
}

torch::Tensor MinedRevisitLoss(const torch::Tensor& from, const torch::Tensor& to,
                               const torch::Tensor& connected, const torch::Tensor& far, float margin_pos,
                               float margin_neg) {
  const auto d = (from - to).norm(2, 1);
  return (connected * torch::relu(d - margin_pos).pow(2) + far * torch::relu(margin_neg - d).pow(2)).mean();
}

torch::Tensor WeightedCrossEntropy(const torch::Tensor& logits, const torch::Tensor& targets,
                                   const torch::Tensor& weights) {
  namespace F = torch::nn::functional;
  return (F::cross_entropy(logits, targets, F::CrossEntropyFuncOptions().reduction(torch::kNone)) * weights)
             .sum() /
         weights.sum();
}

}  // namespace o4a::learn
