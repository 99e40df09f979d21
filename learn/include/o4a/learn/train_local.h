#pragma once
// Joint training of the local backbone h and the inverse kinematics head f† (paper
// §III-C): the contrastive loss of Eq. 2 on consecutive frames plus cross-entropy on
// actions, STOP for (x, x') and NOT_CONNECTED for negatives. Reads images and actions
// only. Checkpoints atomically; --resume continues bit-exactly.
#include <string>

#include "o4a/core/dataset.h"
#include "o4a/core/progress.h"
#include "o4a/learn/options.h"
#include "o4a/learn/training_run.h"

namespace o4a::learn {

struct LocalTrainSummary : TrainingRun {
  bool already_finished = false;  // resumed at its last step: bundle.yaml and the modules left untouched
  // On held-out trajectories (never trained on):
  double val_action_accuracy = 0.0;    // f† picks the recorded action for consecutive frames
  double val_connected_recall = 0.0;   // consecutive frames not called NOT_CONNECTED
  double val_negative_accuracy = 0.0;  // random pairs called NOT_CONNECTED
  std::int64_t val_pairs = 0;
  // Triples (p, q, r) of runs of 9 frames where dead reckoning puts r at least one action further
  // from p than q: the share with d_h(p, q) < d_h(p, r).
  double val_rank_agreement = 0.0;
  std::int64_t val_rank_triples = 0;
  // The last mining of revisits (train_local.revisit_fraction > 0): pairs f† connects by dead
  // reckoning, the others, and the far look-alikes among those.
  std::int64_t mined_connected = 0, mined_not_connected = 0, mined_far = 0;
  std::int64_t mined_registered = 0;       // pairs of two registered trajectories, far ones
  std::int64_t mined_registered_near = 0;  // and of those, the ones within train_ik.registered_far_m
  std::string BriefReport() const;
};

// Writes backbone.pt, ik.pt and bundle.yaml into `bundle_dir`, the loss log to
// logs/local.csv and checkpoints to checkpoints/local.pt. Resuming a finished run writes nothing.
LocalTrainSummary TrainLocal(const DatasetReader& data, const ModelOptions& model,
                             const LocalTrainOptions& options, const std::string& bundle_dir,
                             const std::string& config_yaml, bool resume, const ProgressCallback& progress);

}  // namespace o4a::learn
