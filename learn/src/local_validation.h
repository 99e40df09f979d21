#pragma once
// How h and f† do on held-out trajectories (never trained on): f†'s action on consecutive
// frames and its NOT_CONNECTED on random pairs, and how often d_h orders the frames of runs of 9
// as dead reckoning of the actions does.
#include <cstdint>
#include <vector>

#include "backbone.h"
#include "dead_reckoning.h"
#include "frame_store.h"
#include "inverse_kinematics.h"

namespace o4a::learn {

struct LocalValidation {
  double action_accuracy = 0.0;    // f† picks the recorded action for consecutive frames
  double connected_recall = 0.0;   // consecutive frames not called NOT_CONNECTED
  double negative_accuracy = 0.0;  // random pairs called NOT_CONNECTED
  std::int64_t pairs = 0;
  double rank_agreement = 0.0;  // share of triples with d_h(p, q) < d_h(p, r)
  std::int64_t rank_triples = 0;
};

// `anchors`: the held-out frames with a recorded next action. Leaves both modules in eval mode.
LocalValidation ValidateLocal(BackboneNet& backbone, IkNet& ik, const FrameStore& store,
                              const std::vector<std::int64_t>& anchors, const StepSizes& steps);

}  // namespace o4a::learn
