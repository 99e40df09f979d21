#include <chrono>
#include <cmath>
#include <sstream>

#include "chains.h"
#include "dead_reckoning.h"
#include "dead_reckoning_agreement.h"
#include "embedding_rows.h"
#include "ik_predictions.h"
#include "inverse_kinematics.h"
#include "module_io.h"
#include "o4a/core/errors.h"
#include "o4a/core/pose.h"
#include "o4a/core/rng.h"
#include "o4a/learn/bundle.h"
#include "o4a/learn/torch_runtime.h"
#include "o4a/learn/train_heads.h"
#include "registration.h"
#include "revisits.h"
#include "training_loop.h"

namespace o4a::learn {

std::string IkRefineSummary::BriefReport() const {
  std::ostringstream s;
  s.precision(3);
  s << "ik: " << steps << " steps" << (resumed_at ? " (resumed at " + std::to_string(resumed_at) + ")" : "")
    << ", loss " << first_loss << " -> " << final_loss << "; held-out f†: action accuracy "
    << action_accuracy_before << " -> " << action_accuracy_after << ", near pairs rejected "
    << near_rejection_before << " -> " << near_rejection_after << ", revisits rejected "
    << revisit_rejection_before << " -> " << revisit_rejection_after << " (" << val_pairs << " pairs; "
    << revisit_pairs << " training revisits)";
  if (registered_trajectory_pairs > 0)
    s << ", far registered pairs rejected " << registered_rejection_before << " -> "
      << registered_rejection_after << " (" << registered_pairs << " training pairs, "
      << registered_trajectory_pairs << " trajectory pairs registered"
      << (cycle_inconsistent_pairs
              ? ", " + std::to_string(cycle_inconsistent_pairs) + " more dropped by the cycle check"
              : "")
      << ")";
  if (!dead_reckoning.empty()) s << "; " << dead_reckoning;
  s << ", " << seconds << " s";
  return s.str();
}

namespace {

constexpr int kNotConnected = ToInt(IkClass::kNotConnected);

LabelTolerance ToleranceOf(const IkRefineOptions& o) {
  return {o.label_tolerance_m, DegToRad(o.label_tolerance_deg)};
}

// Draws the refinement's pairs from trajectories with anchors `anchors` (frames with a
// recorded next action), labelled from the actions alone.
class PairSampler {
 public:
  PairSampler(const Chains& chains, std::vector<std::int64_t> anchors, const IkRefineOptions& o,
              StepSizes steps, LabelledPairs revisits, LabelledPairs registered)
      : c_(chains),
        anchors_(std::move(anchors)),
        o_(o),
        steps_(steps),
        tolerance_(ToleranceOf(o)),
        revisits_(std::move(revisits)),
        registered_(std::move(registered)) {}

  void Draw(Rng& rng, int count, LabelledPairs* out) const {
    for (int k = 0; k < count; ++k) {
      const std::int64_t a = Anchor(rng);
      const double r = rng.Uniform();
      double edge = o_.consecutive_fraction;
      if (r < edge) {
        out->Add(a, a + 1, IkClassOfAction(c_.actions[a]));
        continue;
      }
      if (r < (edge += o_.near_fraction)) {
        const std::int64_t j = Along(a, 2 + static_cast<int>(rng.UniformInt(o_.near_max_offset - 1)));
        if (j >= 0) {
          out->Add(a, j, IkClassOf(IntegrateActions(c_.actions, a, j, steps_), steps_, tolerance_));
          continue;
        }
      } else if (r < (edge += o_.reverse_fraction)) {
        const std::int64_t j = Along(a, 1 + static_cast<int>(rng.UniformInt(o_.near_max_offset)));
        if (j >= 0) {
          out->Add(j, a, IkClassOf(IntegrateActions(c_.actions, a, j, steps_).Inverse(), steps_, tolerance_));
          continue;
        }
      } else if (r < (edge += o_.stop_fraction)) {
        out->Add(a, a, ToInt(IkClass::kStop));
        continue;
      } else if (r < (edge += o_.revisit_fraction) && !revisits_.from.empty()) {
        const size_t k = rng.UniformInt(revisits_.from.size());
        out->Add(revisits_.from[k], revisits_.to[k], static_cast<int>(revisits_.label[k]));
        continue;
      } else if (r < (edge += o_.registered_fraction) && !registered_.from.empty()) {
        const size_t k = rng.UniformInt(registered_.from.size());
        out->Add(registered_.from[k], registered_.to[k], kNotConnected);
        continue;
      }
      // Random pairs: different places almost surely (the paper's negatives), but never
      // a pair of the same trajectory close enough to be labelled above.
      std::int64_t b = Anchor(rng);
      while (c_.trajectory[a] == c_.trajectory[b] && std::abs(a - b) <= o_.near_max_offset) b = Anchor(rng);
      out->Add(a, b, kNotConnected);
    }
  }

  // Held-out pairs of fixed composition: every consecutive pair, and every near pair that
  // is NOT_CONNECTED by dead reckoning (sub-sampled to at most `limit` of each).
  void Validation(size_t limit, LabelledPairs* consecutive, LabelledPairs* near) const {
    const size_t stride = std::max<size_t>(1, anchors_.size() / limit);
    for (size_t i = 0; i < anchors_.size(); i += stride) {
      const std::int64_t a = anchors_[i];
      consecutive->Add(a, a + 1, IkClassOfAction(c_.actions[a]));
      for (int k = 2; k <= o_.near_max_offset; k += 3) {
        const std::int64_t j = Along(a, k);
        if (j >= 0 &&
            IkClassOf(IntegrateActions(c_.actions, a, j, steps_), steps_, tolerance_) == kNotConnected)
          near->Add(a, j, kNotConnected);
      }
    }
  }

 private:
  std::int64_t Anchor(Rng& rng) const { return anchors_[rng.UniformInt(anchors_.size())]; }
  // The frame k steps after a on its trajectory, or -1.
  std::int64_t Along(std::int64_t a, int k) const {
    const std::int64_t j = a + k;
    return j < c_.traj_end[c_.trajectory[a]] ? j : -1;
  }

  const Chains& c_;
  std::vector<std::int64_t> anchors_;
  const IkRefineOptions& o_;
  StepSizes steps_;
  LabelTolerance tolerance_;
  LabelledPairs revisits_, registered_;
};

RegisteredSearch RegisteredSearchOf(const IkRefineOptions& o) {
  return MakeRegisteredSearch(o.revisit_radius, o.registered_far_m, o.registration_support,
                              o.registration_cycle_check, o.join_pieces, o.refine_placement);
}

RevisitSearch SearchOf(const IkRefineOptions& o, StepSizes steps) {
  return {o.near_max_offset, o.revisit_radius, steps, ToleranceOf(o)};
}

// The share of pairs whose predicted class equals the label.
double Accuracy(IkNet& ik, const Embeddings& e, const LabelledPairs& p) {
  if (p.from.empty()) return 0.0;
  torch::NoGradGuard no_grad;
  const auto pred = ik->forward(EmbeddingRows(e, p.from), EmbeddingRows(e, p.to)).argmax(1);
  const auto labels = torch::from_blob(const_cast<std::int64_t*>(p.label.data()),
                                       {static_cast<std::int64_t>(p.label.size())}, torch::kInt64);
  return pred.eq(labels).to(torch::kFloat32).mean().item<double>();
}

}  // namespace

IkRefineSummary RefineInverseKinematics(const std::string& bundle_dir, const Embeddings& e,
                                        const DatasetReader& data, const IkRefineOptions& o, bool resume,
                                        const ProgressCallback& progress) {
  std::string why;
  O4A_CHECK(o.IsValid(&why), why);
  const auto started = std::chrono::steady_clock::now();
  SetTorchThreads(o.threads);
  TuneAllocatorForTraining();
  BundleInfo info = ReadBundleInfo(bundle_dir, BundleCheck::kTrustFiles);
  if (!info.has_local)
    throw InputError(bundle_dir, "modules", "the bundle has no f† yet (run `o4a train local`)");
  if (e.dim != info.model.embedding_dim)
    throw InputError("embeddings", "",
                     "dimension " + std::to_string(e.dim) + " differs from the bundle's " +
                         std::to_string(info.model.embedding_dim));
  const Chains chains = LoadChains(data);
  if (chains.size() != e.num)
    throw InputError(data.path(), "",
                     "has " + std::to_string(chains.size()) + " frames but there are " +
                         std::to_string(e.num) + " embeddings (embedded from another dataset?)");
  const StepSizes steps = StepSizesOf(data);

  std::vector<std::int64_t> train_anchors, val_anchors;
  for (std::int32_t t = 0; t < static_cast<std::int32_t>(chains.traj_begin.size()); ++t)
    for (std::int32_t f = chains.traj_begin[t]; f + 1 < chains.traj_end[t]; ++f)
      if (chains.actions[f] >= 0)
        (chains.HeldOut(t, o.validation_fraction) ? val_anchors : train_anchors).push_back(f);
  if (train_anchors.empty())
    throw InputError(data.path(), "action", "no consecutive frame pair to refine f† on");
  // Revisits and registrations relate frames by dead reckoning: over the pieces it holds on.
  const Chains pieces = CutForDeadReckoning(chains, o.dead_reckoning_span);
  const auto held_out = [&](std::int32_t piece) { return pieces.HeldOut(piece, o.validation_fraction); };
  LabelledPairs revisits;
  if (o.revisit_fraction > 0)
    revisits = FindRevisits(pieces, e, SearchOf(o, steps), [&](std::int32_t t) { return !held_out(t); });
  LabelledPairs val_revisits;
  {
    const LabelledPairs all = FindRevisits(pieces, e, SearchOf(o, steps), held_out);
    for (size_t k = 0; k < all.from.size() && val_revisits.from.size() < 4000; ++k)
      if (all.label[k] == kNotConnected) val_revisits.Add(all.from[k], all.to[k], kNotConnected);
  }
  const std::int64_t revisit_count = static_cast<std::int64_t>(revisits.from.size());

  torch::manual_seed(static_cast<std::int64_t>(o.seed));
  IkNet ik(info.model);
  LoadModule(ik, InverseKinematicsPath(bundle_dir));
  IkRefineSummary summary;
  {
    RevisitSearch all_spans = SearchOf(o, steps);
    all_spans.min_offset = 8;
    const LabelledPairs candidates = FindRevisits(chains, e, all_spans, [](std::int32_t) { return true; });
    const DeadReckoningAgreement agreement = MeasureDeadReckoningAgreement(
        chains, steps, candidates.from, candidates.to, IkClasses(ik, e, candidates.from, candidates.to));
    summary.dead_reckoning = agreement.BriefReport();
    summary.dead_reckoning_holding_span = agreement.holding_span;
  }
  RegisteredPairs registered;
  if (o.registered_fraction > 0)
    registered = FindRegisteredPairs(
        pieces, e, steps, RegisteredSearchOf(o),
        [&](const auto& from, const auto& to) { return IkClasses(ik, e, from, to); }, held_out);
  const auto registered_count = static_cast<std::int64_t>(registered.train.size());  // before the move below
  const PairSampler sampler(chains, train_anchors, o, steps, std::move(revisits),
                            std::move(registered.train)),
      validation(chains, val_anchors, o, steps, {}, {});
  LabelledPairs val_consecutive, val_near;
  validation.Validation(2000, &val_consecutive, &val_near);

  summary.val_pairs = static_cast<std::int64_t>(val_consecutive.from.size() + val_near.from.size() +
                                                val_revisits.from.size() + registered.validation.size());
  summary.registered_trajectory_pairs = registered.trajectory_pairs;
  summary.cycle_inconsistent_pairs = registered.cycle_inconsistent_pairs;
  summary.registered_pairs = registered_count;
  ik->eval();
  summary.registered_rejection_before = Accuracy(ik, e, registered.validation);
  summary.action_accuracy_before = Accuracy(ik, e, val_consecutive);
  summary.near_rejection_before = Accuracy(ik, e, val_near);
  summary.revisit_rejection_before = Accuracy(ik, e, val_revisits);
  summary.revisit_pairs = revisit_count;

  torch::optim::Adam optimizer(ik->parameters(), torch::optim::AdamOptions(o.learning_rate));
  Rng rng = Rng(o.seed).Derive(streams::kTraining ^ 0x1C);
  TrainingLoop loop({CheckpointPath(bundle_dir, "ik_refine"), LogPath(bundle_dir, "ik"), "step,loss,accuracy",
                     o.steps, o.checkpoint_every, o.log_every, "", bundle_dir + "/ik"},
                    {{"ik", ik.get()}}, optimizer);
  loop.Resume(resume, &rng);
  ik->train();
  loop.Run(
      [&](int, bool log_due) {
        LabelledPairs batch;
        sampler.Draw(rng, o.batch_size, &batch);
        const auto logits = ik->forward(EmbeddingRows(e, batch.from), EmbeddingRows(e, batch.to));
        const auto labels = torch::from_blob(batch.label.data(), {o.batch_size}, torch::kInt64);
        const auto loss = torch::nn::functional::cross_entropy(logits, labels);
        StepResult r = Descend(optimizer, loss, log_due);
        if (log_due)
          r.log_row.push_back(logits.argmax(1).eq(labels).to(torch::kFloat32).mean().item<double>());
        return r;
      },
      rng, progress);
  ik->eval();
  summary.action_accuracy_after = Accuracy(ik, e, val_consecutive);
  summary.near_rejection_after = Accuracy(ik, e, val_near);
  summary.revisit_rejection_after = Accuracy(ik, e, val_revisits);
  summary.registered_rejection_after = Accuracy(ik, e, registered.validation);
  SaveModule(ik, InverseKinematicsPath(bundle_dir));
  info.ik_refined = true;
  WriteBundleInfo(bundle_dir, info);
  loop.Summarise(started, &summary);
  return summary;
}

}  // namespace o4a::learn
