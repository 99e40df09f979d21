#pragma once
// Revisits mined through h while it trains (train_local.revisit_fraction, o4a's addition): every
// frame is embedded, and the pairs of one trajectory h puts close are labelled by dead reckoning;
// with mine_registered, also the far look-alikes of two trajectories registered through f† (and,
// with the registered search's label_near, their near pairs labelled through the registration).
#include <torch/torch.h>

#include <cstdint>
#include <functional>

#include "backbone.h"
#include "frame_store.h"
#include "inverse_kinematics.h"
#include "local_batch.h"
#include "registration.h"
#include "revisits.h"

namespace o4a::learn {

// The mined pairs as a buffer, so that a checkpoint holds them with the weights and a resumed
// run trains on the same pairs as an uninterrupted one. Rows: from, to, IK class, kind (0 a
// revisit, 1 a revisit dead reckoning puts more than revisit_far_m apart, 2 a far registered pair
// of two trajectories, 3 a registered pair within the registration's far_m).
struct MinedRevisitsImpl : torch::nn::Module {
  MinedRevisitsImpl() { rows = register_buffer("rows", torch::zeros({0, 4}, torch::kInt64)); }
  torch::Tensor rows;
};
TORCH_MODULE(MinedRevisits);

// Every frame through h (no augmentation, eval mode; in bfloat16 when `bfloat16`), then the
// revisits of the trajectories of `pieces` (the store's, or cut by CutForDeadReckoning) where
// keep(t) holds and, when `registered` is given, the registered pairs between them.
torch::Tensor MineRevisits(BackboneNet& backbone, IkNet& ik, const FrameStore& store, const Chains& pieces,
                           const RevisitSearch& search, double far_m, const RegisteredSearch* registered,
                           const std::function<bool(std::int32_t)>& keep, bool bfloat16);

// The rows as the batch sampler draws them.
RevisitPool PoolOf(const torch::Tensor& rows);

// The pool's pairs: connected, not connected, far, and the registered ones (far and near).
struct MinedCounts {
  std::int64_t connected = 0, not_connected = 0, far = 0, registered = 0, registered_near = 0;
};
MinedCounts CountMined(const torch::Tensor& rows);

}  // namespace o4a::learn
