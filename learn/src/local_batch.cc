#include "local_batch.h"

#include <cmath>
#include <cstdlib>

#include "embedding_rows.h"
#include "o4a/core/ik_class.h"

namespace o4a::learn {

std::vector<std::int64_t> SnippetStarts(const Chains& chains, const std::vector<std::int64_t>& anchors,
                                        int L) {
  std::vector<char> is_anchor(static_cast<std::size_t>(chains.size()), 0);
  for (const auto a : anchors) is_anchor[static_cast<std::size_t>(a)] = 1;
  std::vector<std::int64_t> starts;
  for (const auto a : anchors) {
    bool whole = true;
    for (int p = 1; p + 1 < L && whole; ++p)
      whole = is_anchor[static_cast<std::size_t>(a + p)] && chains.trajectory[a + p] == chains.trajectory[a];
    if (whole) starts.push_back(a);
  }
  return starts;
}

SnippetTriples RankTriples(const Chains& chains, const std::vector<std::int64_t>& snippet_start, int L,
                           const StepSizes& steps) {
  const auto n_snippets = static_cast<std::int64_t>(snippet_start.size());
  SnippetTriples t;
  std::vector<double> apart(static_cast<std::size_t>(L * L), 0.0);  // the motion between p and q, in actions
  for (std::int64_t r = 0; r < n_snippets; ++r) {
    for (int p = 0; p < L; ++p)
      for (int q = p + 1; q < L; ++q) {
        // theta comes wrapped to (-π, π]; the motion back from q to p is as long.
        const Motion m = IntegrateActions(chains.actions, snippet_start[r] + p, snippet_start[r] + q, steps);
        apart[p * L + q] = apart[q * L + p] =
            std::hypot(m.x, m.y) / steps.forward_m + std::abs(m.theta) / steps.rotate_rad;
      }
    for (int p = 0; p < L; ++p)
      for (int q = 0; q < L; ++q)
        for (int f = 0; f < L; ++f) {
          if (q == p || f == p || apart[p * L + f] - apart[p * L + q] < 0.99) continue;
          t.anchor.push_back(p * n_snippets + r);
          t.nearer.push_back(q * n_snippets + r);
          t.further.push_back(f * n_snippets + r);
        }
  }
  return t;
}

std::pair<torch::Tensor, torch::Tensor> TripleDistances(const torch::Tensor& x, const SnippetTriples& t) {
  const auto xa = x.index_select(0, RowIndex(t.anchor));
  return {(xa - x.index_select(0, RowIndex(t.nearer))).norm(2, 1),
          (xa - x.index_select(0, RowIndex(t.further))).norm(2, 1)};
}

LocalBatchSampler::LocalBatchSampler(const Chains& chains, std::vector<std::int64_t> anchors,
                                     const LocalTrainOptions& o, StepSizes steps)
    : c_(chains), anchors_(std::move(anchors)), o_(o), steps_(steps) {
  const int B = o.batch_size, L = o.snippet_length;
  n_hard_ = static_cast<int>(std::lround(o.hard_negative_fraction * B));
  n_stop_ = std::max(1, static_cast<int>(std::lround(o.stop_fraction * B)));
  n_mined_ = static_cast<int>(std::lround(o.revisit_fraction * B));
  n_snippets_ = B / (L - 1);
  near_ = std::max(2, L - 1);
  snippets_ = SnippetStarts(c_, anchors_, L);
}

bool LocalBatchSampler::Near(std::int64_t a, std::int64_t b) const {
  return c_.trajectory[a] == c_.trajectory[b] && std::abs(a - b) <= near_;
}

LocalBatch LocalBatchSampler::Draw(Rng& rng, const RevisitPool& mined) const {
  const int B = o_.batch_size, L = o_.snippet_length;
  LocalBatch b;
  b.size = B;
  b.n_snippets = n_snippets_;
  b.snippet_start.resize(n_snippets_);
  for (auto& s0 : b.snippet_start) s0 = snippets_[rng.UniformInt(snippets_.size())];
  auto& rows = b.frames;
  for (int p = 0; p < L; ++p)
    for (const auto s0 : b.snippet_start) rows.push_back(s0 + p);
  const auto anchor = [&](int i) { return rows[i]; };
  const auto positive = [&](int i) { return rows[n_snippets_ + i]; };
  for (int i = 0; i < B; ++i) b.ik_targets.push_back(IkClassOfAction(c_.actions[anchor(i)]));
  b.ik_targets.resize(2 * B, ToInt(IkClass::kNotConnected));  // anchor i against positive i - 1

  for (int i = 0; i < n_hard_; ++i) {
    // A frame a few steps along the same trajectory: close in space, and labelled by
    // dead reckoning of the recorded actions (no pose): usually NOT_CONNECTED, but
    // STOP or an action when the steps cancel out (LEFT then RIGHT, …).
    const int k =
        o_.hard_negative_min_offset +
        static_cast<int>(rng.UniformInt(o_.hard_negative_max_offset - o_.hard_negative_min_offset + 1));
    // Inside snippet r when it is long enough (no frame through h twice), else from anchor i.
    std::int64_t a = anchor(i), from_row = i, row = -1;
    if (k <= L - 1) {
      const int r = i % n_snippets_, p = static_cast<int>(rng.UniformInt(L - k));
      a = b.snippet_start[r] + p;
      from_row = static_cast<std::int64_t>(p) * n_snippets_ + r;
      row = static_cast<std::int64_t>(p + k) * n_snippets_ + r;
    }
    std::int64_t j = a + k;
    int label = ToInt(IkClass::kNotConnected);
    if (j < c_.traj_end[c_.trajectory[a]]) {
      label = IkClassOf(IntegrateActions(c_.actions, a, j, steps_), steps_);
    } else {
      j = anchors_[rng.UniformInt(anchors_.size())];
    }
    if (row < 0) {
      row = static_cast<std::int64_t>(rows.size());
      rows.push_back(j);
    }
    b.hard_from_rows.push_back(from_row);
    b.hard_rows.push_back(row);
    b.ik_targets.push_back(label);
  }

  b.n_stop = n_stop_;
  b.stop_row = static_cast<std::int64_t>(rows.size());
  for (int i = 0; i < n_stop_; ++i) {
    rows.push_back(anchor(i));
    b.ik_targets.push_back(ToInt(IkClass::kStop));
  }

  std::vector<std::int64_t> mined_from, mined_to;
  if (!mined.empty()) {
    for (int i = 0; i < n_mined_; ++i) {
      const auto& pool = (i % 2 == 0 && !mined.connected.empty()) || mined.not_connected.empty()
                             ? mined.connected
                             : mined.not_connected;
      const std::int64_t k = pool[rng.UniformInt(pool.size())];
      mined_from.push_back(mined.from[k]);
      mined_to.push_back(mined.to[k]);
      b.ik_targets.push_back(mined.label[k]);
      b.mined_far.push_back(mined.far[k] ? 1.0f : 0.0f);
    }
  }
  b.n_mined = static_cast<int>(mined_from.size());
  b.mined_row = static_cast<std::int64_t>(rows.size());
  rows.insert(rows.end(), mined_from.begin(), mined_from.end());
  rows.insert(rows.end(), mined_to.begin(), mined_to.end());

  // Eq. 2's negatives are the other pairs of the batch, but not frames of one trajectory within
  // a few steps (or one snippet) of each other.
  b.negative_mask.assign(static_cast<size_t>(B) * B, 1.0f);
  for (int i = 0; i < B; ++i)
    for (int j = 0; j < B; ++j)
      if (Near(anchor(i), positive(j))) b.negative_mask[i * B + j] = 0.0f;
  // The shifted pair may be a true neighbour: leave those out of the cross-entropy.
  b.ik_weights.assign(b.ik_targets.size(), 1.0f);
  std::fill(b.ik_weights.end() - b.n_mined, b.ik_weights.end(), static_cast<float>(o_.revisit_label_weight));
  for (int i = 0; i < B; ++i)
    if (Near(anchor(i), positive((i + B - 1) % B))) b.ik_weights[B + i] = 0.0f;
  return b;
}

}  // namespace o4a::learn
