#pragma once
// The loss of one batch of train_local (h and f† together) on h's embeddings of the batch's rows:
// Eq. 2, the ranking within snippets and the mined revisits for h, and f†'s weighted
// cross-entropy over its five groups of pairs (local_batch.h).
#include <torch/torch.h>

#include "chains.h"
#include "dead_reckoning.h"
#include "inverse_kinematics.h"
#include "local_batch.h"
#include "o4a/learn/options.h"

namespace o4a::learn {

struct LocalLoss {
  torch::Tensor total;          // contrastive + ce_weight · cross_entropy
  torch::Tensor contrastive;    // h's terms
  torch::Tensor cross_entropy;  // f†'s
  torch::Tensor logits;         // f†'s, in the batch's pair order
  torch::Tensor targets;        // their classes
};

// `x`: h's embeddings of batch.frames, in row order.
LocalLoss LocalObjective(IkNet& ik, const torch::Tensor& x, const LocalBatch& batch, const Chains& chains,
                         const LocalTrainOptions& options, const StepSizes& steps);

}  // namespace o4a::learn
