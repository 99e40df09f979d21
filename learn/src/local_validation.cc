#include "local_validation.h"

#include "local_batch.h"

namespace o4a::learn {

LocalValidation ValidateLocal(BackboneNet& backbone, IkNet& ik, const FrameStore& store,
                              const std::vector<std::int64_t>& anchors, const StepSizes& steps) {
  backbone->eval();
  ik->eval();
  torch::NoGradGuard no_grad;
  LocalValidation v;
  std::vector<std::int64_t> va = anchors;
  if (va.size() > 2000) va.resize(2000);
  if (!va.empty()) {
    std::vector<std::int64_t> vp(va.size()), labels(va.size());
    for (size_t i = 0; i < va.size(); ++i) {
      vp[i] = va[i] + 1;
      labels[i] = IkClassOfAction(store.actions[va[i]]);
    }
    const auto xa = backbone->forward(CameraImages(store, va, 0), CameraImages(store, va, 1));
    const auto xp = backbone->forward(CameraImages(store, vp, 0), CameraImages(store, vp, 1));
    const auto pred = ik->forward(xa, xp).argmax(1);
    const auto lab =
        torch::from_blob(labels.data(), {static_cast<std::int64_t>(labels.size())}, torch::kInt64);
    v.action_accuracy = pred.eq(lab).to(torch::kFloat32).mean().item<double>();
    v.connected_recall = pred.ne(ToInt(IkClass::kNotConnected)).to(torch::kFloat32).mean().item<double>();
    // Random pairs: shift by a third of the set (different places, almost surely).
    const auto far =
        ik->forward(xa, torch::roll(xp, {static_cast<std::int64_t>(va.size() / 3 + 1)}, {0})).argmax(1);
    v.negative_accuracy = far.eq(ToInt(IkClass::kNotConnected)).to(torch::kFloat32).mean().item<double>();
    v.pairs = static_cast<std::int64_t>(va.size());
  }
  // Runs of 9 frames that do not overlap: what rank_weight trains.
  constexpr int kRankLength = 9;
  std::vector<std::int64_t> starts;
  for (const auto s0 : SnippetStarts(store, anchors, kRankLength))
    if (starts.empty() || s0 >= starts.back() + kRankLength) starts.push_back(s0);
  if (starts.size() > 200) starts.resize(200);
  const SnippetTriples t = RankTriples(store, starts, kRankLength, steps);
  if (!t.anchor.empty()) {
    std::vector<std::int64_t> frames;
    for (int p = 0; p < kRankLength; ++p)
      for (const auto s0 : starts) frames.push_back(s0 + p);
    const auto [d_near, d_far] =
        TripleDistances(backbone->forward(CameraImages(store, frames, 0), CameraImages(store, frames, 1)), t);
    v.rank_agreement = d_near.lt(d_far).to(torch::kFloat32).mean().item<double>();
    v.rank_triples = static_cast<std::int64_t>(t.anchor.size());
  }
  return v;
}

}  // namespace o4a::learn
