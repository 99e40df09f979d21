#pragma once
// The loss terms of training h and f† (paper §III-C), each on embeddings and labels only.
#include <torch/torch.h>

namespace o4a::learn {

// Eq. 2: consecutive frames (x_i, x'_i) at d_h = m+, and every pair (x_i, x'_j) that
// `negative_mask` [B, B] keeps pushed beyond m− (squared hinges, each term a mean).
torch::Tensor ContrastiveLoss(const torch::Tensor& anchors, const torch::Tensor& positives,
                              const torch::Tensor& negative_mask, float margin_pos, float margin_neg);

// o4a's ranking term: for triples (p, q, r) where r is further from p than q by dead reckoning,
// d_h(p, q) + margin <= d_h(p, r) (squared hinge, mean).
torch::Tensor RankingLoss(const torch::Tensor& d_near, const torch::Tensor& d_far, float margin);

// Mined revisits: pairs f† labels connected are pulled within m+ (closer is fine), far
// look-alikes (`far` 1) pushed beyond m−; the ones in between learn only through f†'s label.
torch::Tensor MinedRevisitLoss(const torch::Tensor& from, const torch::Tensor& to,
                               const torch::Tensor& connected, const torch::Tensor& far, float margin_pos,
                               float margin_neg);

// f†'s cross-entropy over its classes, each pair weighted (weight 0 leaves a pair out).
torch::Tensor WeightedCrossEntropy(const torch::Tensor& logits, const torch::Tensor& targets,
                                   const torch::Tensor& weights);

}  // namespace o4a::learn
