#pragma once
// The batches of training h and f† together (train_local): which frames go through h in one
// forward pass, and which rows of it each loss term pairs. Consecutive pairs come from runs
// (snippets) of L frames of one trajectory, so a frame serves two pairs: frame p of snippet r is
// row p · n_snippets + r, anchor i is row i and its positive row i + n_snippets. Labels come
// from the recorded actions alone (dead reckoning), never from poses.
#include <torch/torch.h>

#include <cstdint>
#include <utility>
#include <vector>

#include "chains.h"
#include "dead_reckoning.h"
#include "o4a/core/rng.h"
#include "o4a/learn/options.h"

namespace o4a::learn {

// Starts of runs of L frames whose L - 1 consecutive pairs are all among `anchors`, in one
// trajectory (L = 2: the anchors themselves).
std::vector<std::int64_t> SnippetStarts(const Chains& chains, const std::vector<std::int64_t>& anchors,
                                        int L);

// Rows (frame p of snippet r is row p · n_snippets + r) of the triples (p, q, r) of one snippet
// where dead reckoning puts r at least one action further from p than q.
struct SnippetTriples {
  std::vector<std::int64_t> anchor, nearer, further;
};
SnippetTriples RankTriples(const Chains& chains, const std::vector<std::int64_t>& snippet_start, int L,
                           const StepSizes& steps);

// d_h(p, q) and d_h(p, r) of each triple, from the embeddings of the rows.
std::pair<torch::Tensor, torch::Tensor> TripleDistances(const torch::Tensor& x, const SnippetTriples& t);

// The mined revisits a batch draws from (see mined_revisits.h): per pair its frames, its IK
// class and whether it is a far look-alike; and the pairs split by connected or not, to draw
// half of each.
struct RevisitPool {
  std::vector<std::int64_t> from, to, label;
  std::vector<char> far;
  std::vector<std::int64_t> connected, not_connected;  // indices into the above
  bool empty() const { return from.empty(); }
};

struct LocalBatch {
  std::vector<std::int64_t> frames;  // through h once each, in row order
  std::vector<std::int64_t> snippet_start;
  int size = 0, n_snippets = 0;  // B anchors: rows [0, B); their positives: rows [n_snippets, n_snippets + B)
  // Hard pairs: same-trajectory frames a few steps apart, labelled by dead reckoning.
  std::vector<std::int64_t> hard_from_rows, hard_rows;
  // STOP pairs (x, x'): anchors 0 … n_stop - 1 against rows [stop_row, stop_row + n_stop).
  std::int64_t stop_row = 0;
  int n_stop = 0;
  // Mined revisits: rows [mined_row, mined_row + n_mined) against the next n_mined rows.
  std::int64_t mined_row = 0;
  int n_mined = 0;
  std::vector<float> mined_far;      // 1 for far look-alikes
  std::vector<float> negative_mask;  // [B, B]: 0 where (anchor i, positive j) may be the same place
  // f†'s pairs in the order (anchor, positive), (anchor, the previous anchor's positive),
  // hard, STOP, mined; their classes and weights in the cross-entropy.
  std::vector<std::int64_t> ik_targets;
  std::vector<float> ik_weights;
};

class LocalBatchSampler {
 public:
  // `anchors`: the training frames with a recorded next action.
  LocalBatchSampler(const Chains& chains, std::vector<std::int64_t> anchors, const LocalTrainOptions& options,
                    StepSizes steps);
  // The snippets to draw from (empty when no run of snippet_length frames is among the anchors).
  const std::vector<std::int64_t>& snippets() const { return snippets_; }
  LocalBatch Draw(Rng& rng, const RevisitPool& mined) const;

 private:
  // Frames of one trajectory within `near_` steps are not each other's negatives.
  bool Near(std::int64_t a, std::int64_t b) const;

  const Chains& c_;
  std::vector<std::int64_t> anchors_, snippets_;
  const LocalTrainOptions& o_;
  StepSizes steps_;
  int n_hard_, n_stop_, n_mined_, n_snippets_, near_;
};

}  // namespace o4a::learn
