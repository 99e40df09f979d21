#include "o4a/learn/train_local.h"

#include <chrono>
#include <cmath>
#include <sstream>

#include "augmentation.h"
#include "backbone.h"
#include "dead_reckoning.h"
#include "frame_store.h"
#include "inverse_kinematics.h"
#include "local_batch.h"
#include "local_objective.h"
#include "local_validation.h"
#include "mined_revisits.h"
#include "module_io.h"
#include "o4a/core/errors.h"
#include "o4a/core/pose.h"
#include "o4a/core/rng.h"
#include "o4a/learn/bundle.h"
#include "o4a/learn/torch_runtime.h"
#include "registration.h"
#include "revisits.h"
#include "training_loop.h"

namespace o4a::learn {

std::string LocalTrainSummary::BriefReport() const {
  std::ostringstream s;
  s.precision(3);
  s << steps << " steps" << (resumed_at ? " (resumed at " + std::to_string(resumed_at) + ")" : "");
  if (already_finished)
    s << ", already finished: the bundle is left as it was";
  else
    s << ", loss " << first_loss << " -> " << final_loss;
  s << "; held-out f†: action accuracy " << val_action_accuracy << ", connected recall "
    << val_connected_recall << ", negatives rejected " << val_negative_accuracy << " (" << val_pairs
    << " pairs); d_h orders " << val_rank_agreement << " of " << val_rank_triples
    << " held-out triples of runs of 9 frames as dead reckoning does";
  if (mined_connected + mined_not_connected > 0)
    s << "; mined revisits: " << mined_connected << " connected, " << mined_not_connected << " not ("
      << mined_far << " far"
      << ")";
  if (mined_registered > 0)
    s << ", " << mined_registered << " of them pairs of two registered trajectories ("
      << mined_registered_near << " near)";
  s << ", " << seconds << " s";
  return s.str();
}

LocalTrainSummary TrainLocal(const DatasetReader& data, const ModelOptions& model, const LocalTrainOptions& o,
                             const std::string& bundle_dir, const std::string& config_yaml, bool resume,
                             const ProgressCallback& progress) {
  std::string why;
  O4A_CHECK(model.IsValid(&why) && o.IsValid(&why), why);
  const bool bfloat16 = UseBFloat16(o.precision, "train_local.precision");  // refused before any work
  const auto started = std::chrono::steady_clock::now();
  SetTorchThreads(o.threads);
  TuneAllocatorForTraining();
  const FrameStore store = LoadFrames(data, model.image_width, model.image_height);

  // Held-out trajectories: every k-th; anchors are frames with a recorded next action.
  const int n_traj = static_cast<int>(store.traj_begin.size());
  std::vector<std::int64_t> train_anchors, val_anchors;
  for (int t = 0; t < n_traj; ++t) {
    const bool held_out = store.HeldOut(t, o.validation_fraction);
    for (std::int32_t f = store.traj_begin[t]; f + 1 < store.traj_end[t]; ++f)
      if (store.actions[f] >= 0) (held_out ? val_anchors : train_anchors).push_back(f);
  }
  if (train_anchors.size() < 8)
    throw InputError(
        data.path(), "action",
        "too few consecutive frame pairs to train on (" + std::to_string(train_anchors.size()) + ")");

  torch::manual_seed(static_cast<std::int64_t>(o.seed));
  BackboneNet backbone(model);
  IkNet ik(model);
  std::vector<torch::Tensor> params = backbone->parameters();
  for (auto& p : ik->parameters()) params.push_back(p);
  torch::optim::Adam optimizer(params, torch::optim::AdamOptions(o.learning_rate));
  const Augmenter augment(model.image_height, model.image_width, o.seed);
  Rng rng = Rng(o.seed).Derive(streams::kTraining);

  MinedRevisits mined;
  TrainingLoop::Modules modules{{"backbone", backbone.get()}, {"ik", ik.get()}};
  if (o.revisit_fraction > 0) modules.emplace_back("mined", mined.get());
  TrainingLoop loop({CheckpointPath(bundle_dir, "local"), LogPath(bundle_dir, "local"),
                     "step,loss,contrastive,cross_entropy,action_accuracy", o.steps, o.checkpoint_every,
                     o.log_every, "", bundle_dir},
                    modules, optimizer);
  LocalTrainSummary summary;
  loop.Resume(resume, &rng);
  // A finished run resumed: the bundle already holds its h and f† and maybe what later stages
  // added (the refined f†, f, p+, step_distance), which rewriting it would drop.
  summary.already_finished = resume && loop.resumed_at() >= o.steps && [&] {
    try {
      return ReadBundleInfo(bundle_dir, BundleCheck::kTrustFiles).has_local;
    } catch (const InputError&) {
      return false;
    }
  }();

  const StepSizes steps = StepSizesOf(data);
  const LocalBatchSampler sampler(store, train_anchors, o, steps);
  if (sampler.snippets().empty())
    throw InputError(data.path(), "action",
                     "no run of train_local.snippet_length = " + std::to_string(o.snippet_length) +
                         " consecutive frames to train on");
  const RevisitSearch search{o.hard_negative_max_offset,
                             o.revisit_radius,
                             steps,
                             {o.label_tolerance_m, DegToRad(o.label_tolerance_deg)}};
  const Chains pieces = CutForDeadReckoning(store, o.dead_reckoning_span);
  const auto trains_on = [&](std::int32_t t) { return !pieces.HeldOut(t, o.validation_fraction); };
  if (mined->rows.numel() > 0 && mined->rows.slice(1, 0, 2).max().item<std::int64_t>() >= store.size())
    throw InputError(CheckpointPath(bundle_dir, "local"), "mined",
                     "revisits of another dataset (resume with the dataset it was trained on)");
  RevisitPool pool = PoolOf(mined->rows);
  MinedCounts mined_counts = CountMined(mined->rows);
  RegisteredSearch registered =
      MakeRegisteredSearch(o.revisit_radius, o.registered_far_m, o.registration_support,
                           o.registration_cycle_check, o.join_pieces, o.refine_placement);
  registered.label_near = o.mine_registered_near;
  registered.near_tolerance = search.tolerance;
  const bool mines = std::lround(o.revisit_fraction * o.batch_size) > 0;
  backbone->train();
  ik->train();
  loop.Run(
      [&](int step, bool log_due) {
        ScheduleLearningRate(optimizer, o.lr_schedule, o.learning_rate, step, o.steps);
        if (mines && step > 1 && (step - 1) % o.mine_every == 0) {
          // set_, not assignment: the checkpoint saves the registered buffer, this very tensor.
          mined->rows.set_(MineRevisits(backbone, ik, store, pieces, search, o.revisit_far_m,
                                        o.mine_registered ? &registered : nullptr, trains_on, bfloat16));
          pool = PoolOf(mined->rows);
          mined_counts = CountMined(mined->rows);
        }
        const LocalBatch batch = sampler.Draw(rng, pool);
        const auto views =
            o.augment
                ? augment.Views(store.images, batch.frames, rng)
                : torch::cat({CameraImages(store, batch.frames, 0), CameraImages(store, batch.frames, 1)});
        const LocalLoss loss = [&] {
          const BFloat16Autocast autocast(bfloat16);
          return LocalObjective(ik, backbone->ForwardViews(views).to(torch::kFloat32), batch, store, o,
                                steps);
        }();
        StepResult r = Descend(optimizer, loss.total, log_due);
        if (log_due) {
          const int B = batch.size;
          const double acc = loss.logits.slice(0, 0, B)
                                 .argmax(1)
                                 .eq(loss.targets.slice(0, 0, B))
                                 .to(torch::kFloat32)
                                 .mean()
                                 .item<double>();
          r.log_row = {r.loss, loss.contrastive.item<double>(), loss.cross_entropy.item<double>(), acc};
        }
        return r;
      },
      rng, progress);
  summary.mined_connected = mined_counts.connected;
  summary.mined_not_connected = mined_counts.not_connected;
  summary.mined_far = mined_counts.far;
  summary.mined_registered = mined_counts.registered;
  summary.mined_registered_near = mined_counts.registered_near;

  const LocalValidation v = ValidateLocal(backbone, ik, store, val_anchors, steps);
  summary.val_action_accuracy = v.action_accuracy;
  summary.val_connected_recall = v.connected_recall;
  summary.val_negative_accuracy = v.negative_accuracy;
  summary.val_pairs = v.pairs;
  summary.val_rank_agreement = v.rank_agreement;
  summary.val_rank_triples = v.rank_triples;

  if (!summary.already_finished) {
    SaveModule(backbone, BackbonePath(bundle_dir));
    SaveModule(ik, InverseKinematicsPath(bundle_dir));
    BundleInfo info;
    info.model = model;
    for (const auto& e : data.environments()) info.environments.push_back(e.name);
    info.has_local = true;
    info.config_yaml = config_yaml;
    WriteBundleInfo(bundle_dir, info);
  }
  loop.Summarise(started, &summary);
  return summary;
}

}  // namespace o4a::learn
