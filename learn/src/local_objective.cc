#include "local_objective.h"

#include "embedding_rows.h"
#include "losses.h"
#include "o4a/core/ik_class.h"

namespace o4a::learn {

LocalLoss LocalObjective(IkNet& ik, const torch::Tensor& x, const LocalBatch& batch, const Chains& chains,
                         const LocalTrainOptions& o, const StepSizes& steps) {
  const float m_pos = static_cast<float>(o.margin_pos), m_neg = static_cast<float>(o.margin_neg);
  const int B = batch.size, M = batch.n_mined;
  const auto xa = x.slice(0, 0, B), xp = x.slice(0, batch.n_snippets, batch.n_snippets + B);
  const auto xh_from = x.index_select(0, RowIndex(batch.hard_from_rows));
  const auto xh = x.index_select(0, RowIndex(batch.hard_rows));
  const auto xs = x.slice(0, batch.stop_row, batch.stop_row + batch.n_stop);
  const auto xm_from = x.slice(0, batch.mined_row, batch.mined_row + M);
  const auto xm_to = x.slice(0, batch.mined_row + M, batch.mined_row + 2 * M);

  LocalLoss l;
  // h: Eq. 2, the ranking within snippets, the mined revisits.
  // The hard pairs stay out of Eq. 2: frames k steps apart are within k·m+ by the triangle
  // inequality, so pushing them to m- would fight the positives.
  const auto mask = torch::from_blob(const_cast<float*>(batch.negative_mask.data()), {B, B}).clone();
  l.contrastive = ContrastiveLoss(xa, xp, mask, m_pos, m_neg);
  if (o.rank_weight > 0) {
    const SnippetTriples t = RankTriples(chains, batch.snippet_start, o.snippet_length, steps);
    if (!t.anchor.empty()) {
      const auto [d_near, d_far] = TripleDistances(x, t);
      l.contrastive = l.contrastive + static_cast<float>(o.rank_weight) *
                                          RankingLoss(d_near, d_far, static_cast<float>(o.rank_margin));
    }
  }
  l.targets = RowIndex(batch.ik_targets);
  if (M > 0) {
    const auto far = torch::from_blob(const_cast<float*>(batch.mined_far.data()), {M}).clone();
    const auto connected =
        l.targets.slice(0, l.targets.size(0) - M).ne(ToInt(IkClass::kNotConnected)).to(torch::kFloat32);
    l.contrastive = l.contrastive + MinedRevisitLoss(xm_from, xm_to, connected, far, m_pos, m_neg);
  }

  // f†: actions for consecutive pairs, NOT_CONNECTED for the other pairs of the batch,
  // dead reckoning's class for the hard ones, STOP for (x, x'), f†'s label for the mined.
  // float32 logits: under bfloat16 autocast only f†'s matrix products are in bfloat16.
  l.logits =
      torch::cat({ik->forward(xa, xp), ik->forward(xa, torch::roll(xp, {1}, {0})), ik->forward(xh_from, xh),
                  ik->forward(xa.slice(0, 0, batch.n_stop), xs), ik->forward(xm_from, xm_to)},
                 0)
          .to(torch::kFloat32);
  const auto weights = torch::from_blob(const_cast<float*>(batch.ik_weights.data()),
                                        {static_cast<std::int64_t>(batch.ik_weights.size())})
                           .clone();
  l.cross_entropy = WeightedCrossEntropy(l.logits, l.targets, weights);
  l.total = l.contrastive + static_cast<float>(o.ce_weight) * l.cross_entropy;
  return l;
}

}  // namespace o4a::learn
