#include "o4a/learn/train_local.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <utility>

#include "dead_reckoning.h"
#include "frame_store.h"
#include "module_io.h"
#include "networks.h"
#include "ik_classes.h"
#include "registration.h"
#include "revisits.h"
#include "o4a/core/errors.h"
#include "o4a/core/pose.h"
#include "o4a/core/rng.h"
#include "o4a/learn/bundle.h"
#include "o4a/learn/torch_runtime.h"
#include "training_log.h"

namespace o4a::learn {

namespace fs = std::filesystem;

std::string LocalTrainSummary::BriefReport() const {
  std::ostringstream s;
  s.precision(3);
  s << steps << " steps" << (resumed_at ? " (resumed at " + std::to_string(resumed_at) + ")" : "");
  if (already_finished) s << ", already finished: the bundle is left as it was";
  else s << ", loss " << first_loss << " -> " << final_loss;
  s << "; held-out f†: action accuracy " << val_action_accuracy
    << ", connected recall " << val_connected_recall << ", negatives rejected " << val_negative_accuracy << " ("
    << val_pairs << " pairs); d_h orders " << val_rank_agreement << " of " << val_rank_triples
    << " held-out triples of runs of 9 frames as dead reckoning does";
  if (mined_connected + mined_not_connected > 0)
    s << "; mined revisits: " << mined_connected << " connected, " << mined_not_connected << " not (" << mined_far
      << " far" << (mined_registered ? ", " + std::to_string(mined_registered) + " of them registered pairs of two trajectories" : "")
      << ")";
  s << ", " << seconds << " s";
  return s.str();
}

namespace {

// Per-image brightness/contrast, additive noise from a fixed bank and small shifts,
// all drawn from our Rng so a resumed run augments exactly as an uninterrupted one.
class Augmenter {
 public:
  Augmenter(int height, int width, std::uint64_t seed) {
    torch::manual_seed(static_cast<std::int64_t>(seed));
    bank_ = torch::randn({16, 3, height, width}) * 0.03;
  }
  torch::Tensor Apply(torch::Tensor x, Rng& rng) const {
    const auto b = x.size(0);
    std::vector<float> contrast(b), bright(b);
    std::vector<std::int64_t> noise(b);
    for (std::int64_t i = 0; i < b; ++i) {
      contrast[i] = static_cast<float>(rng.Uniform(0.8, 1.2));
      bright[i] = static_cast<float>(rng.Uniform(-0.1, 0.1));
      noise[i] = static_cast<std::int64_t>(rng.UniformInt(16));
    }
    const auto c = torch::from_blob(contrast.data(), {b, 1, 1, 1}).clone();
    const auto br = torch::from_blob(bright.data(), {b, 1, 1, 1}).clone();
    const auto idx = torch::from_blob(noise.data(), {b}, torch::kInt64).clone();
    x = x * c + br + bank_.index_select(0, idx);
    // One random shift of up to 2 px for the whole batch keeps this cheap.
    const auto dx = static_cast<std::int64_t>(rng.UniformInt(5)) - 2;
    const auto dy = static_cast<std::int64_t>(rng.UniformInt(5)) - 2;
    return torch::roll(x, {dy, dx}, {2, 3});
  }

 private:
  torch::Tensor bank_;
};

struct Batch {
  std::vector<std::int64_t> anchors, positives, stop;
  std::vector<std::int64_t> labels;  // IK class of (anchor, positive)
  std::vector<std::int64_t> hard_labels;
  std::vector<std::int64_t> mined_from, mined_to, mined_labels;
  std::vector<float> mined_far;
};

// Frame or row indices as an index tensor (a copy: it may outlive the vector in autograd).
torch::Tensor RowIndex(const std::vector<std::int64_t>& rows) {
  return torch::from_blob(const_cast<std::int64_t*>(rows.data()), {static_cast<std::int64_t>(rows.size())},
                          torch::kInt64)
      .clone();
}

torch::Tensor Gather(const FrameStore& s, const std::vector<std::int64_t>& idx, int camera) {
  return ImagesToTensor(s.images.index_select(0, RowIndex(idx)).select(1, camera));
}

// Starts of runs of L frames whose L - 1 consecutive pairs are all among `anchors`, in one
// trajectory (L = 2: the anchors themselves).
std::vector<std::int64_t> SnippetStarts(const FrameStore& store, const std::vector<std::int64_t>& anchors, int L) {
  std::vector<char> is_anchor(static_cast<std::size_t>(store.size()), 0);
  for (const auto a : anchors) is_anchor[static_cast<std::size_t>(a)] = 1;
  std::vector<std::int64_t> starts;
  for (const auto a : anchors) {
    bool whole = true;
    for (int p = 1; p + 1 < L && whole; ++p)
      whole = is_anchor[static_cast<std::size_t>(a + p)] && store.trajectory[a + p] == store.trajectory[a];
    if (whole) starts.push_back(a);
  }
  return starts;
}

// Rows (frame p of snippet r is row p · n_snippets + r) of the triples (p, q, r) of one snippet
// where dead reckoning puts r at least one action further from p than q.
struct SnippetTriples {
  std::vector<std::int64_t> anchor, nearer, further;
};

SnippetTriples RankTriples(const FrameStore& store, const std::vector<std::int64_t>& snippet_start, int L,
                           const StepSizes& steps) {
  const auto n_snippets = static_cast<std::int64_t>(snippet_start.size());
  SnippetTriples t;
  std::vector<double> apart(static_cast<std::size_t>(L * L), 0.0);  // the motion between p and q, in actions
  for (std::int64_t r = 0; r < n_snippets; ++r) {
    for (int p = 0; p < L; ++p)
      for (int q = p + 1; q < L; ++q) {
        // theta comes wrapped to (-π, π]; the motion back from q to p is as long.
        const Motion m = IntegrateActions(store.actions, snippet_start[r] + p, snippet_start[r] + q, steps);
        apart[p * L + q] = apart[q * L + p] = std::hypot(m.x, m.y) / steps.forward_m + std::abs(m.theta) / steps.rotate_rad;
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

// d_h(p, q) and d_h(p, r) of each triple, from the embeddings of the rows.
std::pair<torch::Tensor, torch::Tensor> TripleDistances(const torch::Tensor& x, const SnippetTriples& t) {
  const auto xa = x.index_select(0, RowIndex(t.anchor));
  return {(xa - x.index_select(0, RowIndex(t.nearer))).norm(2, 1), (xa - x.index_select(0, RowIndex(t.further))).norm(2, 1)};
}

// The mined revisits as a buffer, so that a checkpoint holds them with the weights and a
// resumed run trains on the same pairs as an uninterrupted one. Rows: from, to, IK label,
// far (1 when dead reckoning puts them more than revisit_far_m apart, 2 for registered pairs
// of two trajectories).
struct MinedRevisitsImpl : torch::nn::Module {
  MinedRevisitsImpl() { rows = register_buffer("rows", torch::zeros({0, 4}, torch::kInt64)); }
  torch::Tensor rows;
};
TORCH_MODULE(MinedRevisits);

// Every frame through h (no augmentation, eval mode), then the revisits of the training
// trajectories and, when `registered` is given, the far registered pairs between them.
torch::Tensor MineRevisits(BackboneNet& backbone, IkNet& ik, const FrameStore& store, const RevisitSearch& search,
                           double far_m, const RegisteredSearch* registered,
                           const std::function<bool(std::int32_t)>& keep) {
  torch::NoGradGuard no_grad;
  backbone->eval();
  Embeddings e;
  e.num = store.size();
  e.dim = 0;
  constexpr std::int64_t kChunk = 512;
  for (std::int64_t begin = 0; begin < e.num; begin += kChunk) {
    std::vector<std::int64_t> idx;
    for (std::int64_t i = begin; i < std::min(e.num, begin + kChunk); ++i) idx.push_back(i);
    const auto x = backbone->forward(Gather(store, idx, 0), Gather(store, idx, 1)).contiguous();
    if (e.dim == 0) {
      e.dim = x.size(1);
      e.values.resize(static_cast<size_t>(e.num * e.dim));
    }
    std::copy_n(x.data_ptr<float>(), x.numel(), e.values.data() + begin * e.dim);
  }
  backbone->train();
  const LabelledPairs pairs = FindRevisits(store, e, search, keep);
  LabelledPairs across;
  if (registered)
    across = FindRegisteredPairs(store, e, search.steps, *registered,
                                 [&](const auto& from, const auto& to) { return IkClasses(ik, e, from, to); },
                                 [&](std::int32_t t) { return !keep(t); })
                 .train;
  auto rows = torch::empty({static_cast<std::int64_t>(pairs.size() + across.size()), 4}, torch::kInt64);
  auto r = rows.accessor<std::int64_t, 2>();
  for (size_t k = 0; k < pairs.size(); ++k) {
    r[k][0] = pairs.from[k];
    r[k][1] = pairs.to[k];
    r[k][2] = pairs.label[k];
    r[k][3] = pairs.label[k] == 0 && pairs.distance_m[k] > far_m ? 1 : 0;
  }
  for (size_t k = 0; k < across.size(); ++k) {
    const auto row = static_cast<std::int64_t>(pairs.size() + k);
    r[row][0] = across.from[k];
    r[row][1] = across.to[k];
    r[row][2] = 0;
    r[row][3] = 2;
  }
  return rows;
}

// Row indices of the connected and of the NOT_CONNECTED mined pairs, to draw half of each.
struct MinedIndex {
  std::vector<std::int64_t> connected, not_connected;
  explicit MinedIndex(const torch::Tensor& rows) {
    const auto r = rows.accessor<std::int64_t, 2>();
    for (std::int64_t k = 0; k < rows.size(0); ++k) (r[k][2] != 0 ? connected : not_connected).push_back(k);
  }
};

}  // namespace

LocalTrainSummary TrainLocal(const DatasetReader& data, const ModelOptions& model, const LocalTrainOptions& o,
                             const std::string& bundle_dir, const std::string& config_yaml, bool resume,
                             const ProgressCallback& progress) {
  std::string why;
  O4A_CHECK(model.IsValid(&why) && o.IsValid(&why), why);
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
    throw InputError(data.path(), "action", "too few consecutive frame pairs to train on (" +
                                                std::to_string(train_anchors.size()) + ")");

  torch::manual_seed(static_cast<std::int64_t>(o.seed));
  BackboneNet backbone(model);
  IkNet ik(model);
  std::vector<torch::Tensor> params = backbone->parameters();
  for (auto& p : ik->parameters()) params.push_back(p);
  torch::optim::Adam optimizer(params, torch::optim::AdamOptions(o.learning_rate));
  const Augmenter augment(model.image_height, model.image_width, o.seed);
  Rng rng = Rng(o.seed).Derive(streams::kTraining);

  const std::string ckpt = (fs::path(bundle_dir) / "checkpoints" / "local.pt").string();
  MinedRevisits mined;
  std::vector<std::pair<std::string, torch::nn::Module*>> modules{{"backbone", backbone.get()}, {"ik", ik.get()}};
  if (o.revisit_fraction > 0) modules.emplace_back("mined", mined.get());
  Checkpoint state;
  LocalTrainSummary summary;
  if (resume && LoadCheckpoint(ckpt, modules, optimizer, &state)) {
    rng.SetState(state.rng_state);
    summary.resumed_at = state.step;
  }
  // A finished run resumed: the bundle already holds its h and f† and maybe what later stages
  // added (the refined f†, f, p+, step_distance), which rewriting it would drop.
  summary.already_finished = resume && state.step >= o.steps && [&] {
    try {
      return ReadBundleInfo(bundle_dir).has_local;
    } catch (const InputError&) {
      return false;
    }
  }();
  CsvLog log((fs::path(bundle_dir) / "logs" / "local.csv").string(), "step,loss,contrastive,cross_entropy,action_accuracy",
             resume ? state.step : -1);

  const StepSizes steps = StepSizesOf(data);
  const int B = o.batch_size;
  const int n_hard = static_cast<int>(std::lround(o.hard_negative_fraction * B));
  const int n_stop = std::max(1, static_cast<int>(std::lround(o.stop_fraction * B)));
  const int n_mined = static_cast<int>(std::lround(o.revisit_fraction * B));
  const float m_pos = static_cast<float>(o.margin_pos), m_neg = static_cast<float>(o.margin_neg);
  // Consecutive pairs from runs of L frames of the training anchors.
  const int L = o.snippet_length, n_snippets = B / (L - 1), near = std::max(2, L - 1);
  const std::vector<std::int64_t> train_snippets = SnippetStarts(store, train_anchors, L);
  if (train_snippets.empty())
    throw InputError(data.path(), "action",
                     "no run of train_local.snippet_length = " + std::to_string(L) + " consecutive frames to train on");
  const RevisitSearch search{o.hard_negative_max_offset, o.revisit_radius, steps,
                             {o.label_tolerance_m, DegToRad(o.label_tolerance_deg)}};
  const auto trains_on = [&](std::int32_t t) { return !store.HeldOut(t, o.validation_fraction); };
  if (mined->rows.numel() > 0 && mined->rows.slice(1, 0, 2).max().item<std::int64_t>() >= store.size())
    throw InputError(ckpt, "mined", "revisits of another dataset (resume with the dataset it was trained on)");
  MinedIndex mined_index(mined->rows);
  const auto count_mined = [&] {
    summary.mined_connected = static_cast<std::int64_t>(mined_index.connected.size());
    summary.mined_not_connected = static_cast<std::int64_t>(mined_index.not_connected.size());
    summary.mined_far = mined->rows.numel() ? mined->rows.select(1, 3).ne(0).sum().item<std::int64_t>() : 0;
    summary.mined_registered = mined->rows.numel() ? mined->rows.select(1, 3).eq(2).sum().item<std::int64_t>() : 0;
  };
  count_mined();
  const RegisteredSearch registered = MakeRegisteredSearch(
      o.revisit_radius, o.registered_far_m, o.registration_support, o.registration_cycle_check);
  std::vector<double> losses;
  StepKeeper keeper(ckpt, modules, optimizer, o.steps, o.checkpoint_every, "", bundle_dir);
  backbone->train();
  ik->train();
  for (int step = state.step + 1; step <= o.steps; ++step) {
    if (o.lr_schedule == "cosine") {
      // A function of the step alone, so a resumed run follows the same schedule.
      const double lr = 0.5 * o.learning_rate * (1.0 + std::cos(kPi * (step - 1) / o.steps));
      for (auto& group : optimizer.param_groups())
        static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
    }
    if (n_mined > 0 && step > 1 && (step - 1) % o.mine_every == 0) {
      // set_, not assignment: the checkpoint saves the registered buffer, this very tensor.
      mined->rows.set_(MineRevisits(backbone, ik, store, search, o.revisit_far_m, o.mine_registered ? &registered : nullptr,
                                    trains_on));
      mined_index = MinedIndex(mined->rows);
      count_mined();
    }
    // The snippets' frames go through h once each, row p · n_snippets + r for the p-th frame
    // of snippet r: anchor i is row i, its positive row i + n_snippets.
    Batch batch;
    std::vector<std::int64_t> snippet_start(n_snippets);
    for (auto& s0 : snippet_start) s0 = train_snippets[rng.UniformInt(train_snippets.size())];
    std::vector<std::int64_t> all;
    for (int p = 0; p < L; ++p)
      for (const auto s0 : snippet_start) all.push_back(s0 + p);
    batch.anchors.assign(all.begin(), all.begin() + B);
    batch.positives.assign(all.begin() + n_snippets, all.begin() + n_snippets + B);
    for (const auto a : batch.anchors) batch.labels.push_back(store.actions[a] + 1);
    std::vector<std::int64_t> hard_from_rows, hard_rows;
    for (int i = 0; i < n_hard; ++i) {
      // A frame a few steps along the same trajectory: close in space, and labelled by
      // dead reckoning of the recorded actions (no pose): usually NOT_CONNECTED, but
      // STOP or an action when the steps cancel out (LEFT then RIGHT, …).
      const int k = o.hard_negative_min_offset +
                    static_cast<int>(rng.UniformInt(o.hard_negative_max_offset - o.hard_negative_min_offset + 1));
      // Inside snippet r when it is long enough (no frame through h twice), else from anchor i.
      std::int64_t a = batch.anchors[i], from_row = i, row = -1;
      if (k <= L - 1) {
        const int r = i % n_snippets, p = static_cast<int>(rng.UniformInt(L - k));
        a = snippet_start[r] + p;
        from_row = static_cast<std::int64_t>(p) * n_snippets + r;
        row = static_cast<std::int64_t>(p + k) * n_snippets + r;
      }
      std::int64_t j = a + k;
      int label = 0;
      if (j < store.traj_end[store.trajectory[a]]) {
        label = IkClassOf(IntegrateActions(store.actions, a, j, steps), steps);
      } else {
        j = train_anchors[rng.UniformInt(train_anchors.size())];
      }
      if (row < 0) {
        row = static_cast<std::int64_t>(all.size());
        all.push_back(j);
      }
      hard_from_rows.push_back(from_row);
      hard_rows.push_back(row);
      batch.hard_labels.push_back(label);
    }
    for (int i = 0; i < n_stop; ++i) batch.stop.push_back(batch.anchors[i]);
    if (!mined_index.connected.empty() || !mined_index.not_connected.empty()) {
      const auto rows = mined->rows.accessor<std::int64_t, 2>();
      for (int i = 0; i < n_mined; ++i) {
        const auto& pool = (i % 2 == 0 && !mined_index.connected.empty()) || mined_index.not_connected.empty()
                               ? mined_index.connected
                               : mined_index.not_connected;
        const std::int64_t k = pool[rng.UniformInt(pool.size())];
        batch.mined_from.push_back(rows[k][0]);
        batch.mined_to.push_back(rows[k][1]);
        batch.mined_labels.push_back(rows[k][2]);
        batch.mined_far.push_back(rows[k][3] != 0 ? 1.0f : 0.0f);
      }
    }
    const int M = static_cast<int>(batch.mined_from.size());

    const std::int64_t stop_at = static_cast<std::int64_t>(all.size());
    all.insert(all.end(), batch.stop.begin(), batch.stop.end());
    all.insert(all.end(), batch.mined_from.begin(), batch.mined_from.end());
    all.insert(all.end(), batch.mined_to.begin(), batch.mined_to.end());
    auto front = Gather(store, all, 0), back = Gather(store, all, 1);
    if (o.augment) {
      front = augment.Apply(front, rng);
      back = augment.Apply(back, rng);
    }
    const auto x = backbone->forward(front, back);
    const auto xa = x.slice(0, 0, B), xp = x.slice(0, n_snippets, n_snippets + B);
    const auto xh_from = x.index_select(0, RowIndex(hard_from_rows)), xh = x.index_select(0, RowIndex(hard_rows));
    const auto xs = x.slice(0, stop_at, stop_at + n_stop);
    const std::int64_t mined_at = stop_at + n_stop;
    const auto xm_from = x.slice(0, mined_at, mined_at + M), xm_to = x.slice(0, mined_at + M, mined_at + 2 * M);

    // Eq. 2: positives at distance m+, negatives (other pairs of the batch, and the
    // hard ones) pushed beyond m-. Pairs of the same trajectory within 2 steps (or one
    // snippet) are not treated as negatives.
    const auto pos_term = (m_pos - (xa - xp).norm(2, 1)).pow(2).mean();
    auto dist = torch::cdist(xa, xp);
    std::vector<float> mask_values(static_cast<size_t>(B) * B, 1.0f);
    for (int i = 0; i < B; ++i)
      for (int j = 0; j < B; ++j) {
        const auto fi = batch.anchors[i], fj = batch.positives[j];
        if (store.trajectory[fi] == store.trajectory[fj] && std::abs(fi - fj) <= near) mask_values[i * B + j] = 0.0f;
      }
    const auto mask = torch::from_blob(mask_values.data(), {B, B}).clone();
    // The hard pairs stay out of this term: frames k steps apart are within k·m+ by the
    // triangle inequality, so pushing them to m- would fight the positives.
    const auto neg_term = (torch::relu(m_neg - dist).pow(2) * mask).sum() / mask.sum().clamp_min(1.0);
    auto contrastive = pos_term + neg_term;
    if (o.rank_weight > 0) {
      const SnippetTriples t = RankTriples(store, snippet_start, L, steps);
      if (!t.anchor.empty()) {
        const auto [d_near, d_far] = TripleDistances(x, t);
        contrastive = contrastive + static_cast<float>(o.rank_weight) *
                                        torch::relu(d_near - d_far + static_cast<float>(o.rank_margin)).pow(2).mean();
      }
    }
    const auto mined_targets = torch::from_blob(batch.mined_labels.data(), {M}, torch::kInt64).clone();
    if (M > 0) {
      // Mined revisits: connected ones within m+ (closer is fine), far look-alikes beyond m-;
      // the ones in between only through f†'s label.
      const auto d = (xm_from - xm_to).norm(2, 1);
      const auto far = torch::from_blob(batch.mined_far.data(), {M}).clone();
      const auto connected = mined_targets.ne(0).to(torch::kFloat32);
      contrastive = contrastive + (connected * torch::relu(d - m_pos).pow(2) + far * torch::relu(m_neg - d).pow(2)).mean();
    }

    // f†: actions for consecutive pairs, NOT_CONNECTED for negatives, STOP for (x, x').
    const auto labels = torch::from_blob(batch.labels.data(), {B}, torch::kInt64).clone();
    const auto shifted = torch::roll(xp, {1}, {0});
    auto logits = torch::cat({ik->forward(xa, xp), ik->forward(xa, shifted), ik->forward(xh_from, xh),
                              ik->forward(xa.slice(0, 0, n_stop), xs), ik->forward(xm_from, xm_to)},
                             0);
    const auto hard_labels = torch::from_blob(batch.hard_labels.data(), {n_hard}, torch::kInt64).clone();
    auto targets = torch::cat(
        {labels, torch::zeros({B}, torch::kInt64), hard_labels, torch::ones({n_stop}, torch::kInt64), mined_targets});
    // The shifted pair may be a true neighbour: leave those out of the loss.
    std::vector<float> weights(static_cast<size_t>(2 * B + n_hard + n_stop + M), 1.0f);
    std::fill(weights.end() - M, weights.end(), static_cast<float>(o.revisit_label_weight));
    for (int i = 0; i < B; ++i) {
      const auto fi = batch.anchors[i], fj = batch.positives[(i + B - 1) % B];
      if (store.trajectory[fi] == store.trajectory[fj] && std::abs(fi - fj) <= near) weights[B + i] = 0.0f;
    }
    const auto w = torch::from_blob(weights.data(), {static_cast<std::int64_t>(weights.size())}).clone();
    const auto ce = (torch::nn::functional::cross_entropy(
                         logits, targets, torch::nn::functional::CrossEntropyFuncOptions().reduction(torch::kNone)) *
                     w)
                        .sum() /
                    w.sum();
    const auto loss = contrastive + static_cast<float>(o.ce_weight) * ce;
    optimizer.zero_grad();
    loss.backward();
    optimizer.step();

    const double loss_value = loss.item<double>();
    if (!std::isfinite(loss_value)) throw InputError(data.path(), "", "training diverged (loss is not finite) at step " + std::to_string(step));
    losses.push_back(loss_value);
    if (step % o.log_every == 0 || step == o.steps) {
      const double acc = logits.slice(0, 0, B).argmax(1).eq(labels).to(torch::kFloat32).mean().item<double>();
      log.Row(step, {loss_value, contrastive.item<double>(), ce.item<double>(), acc});
    }
    keeper.After(step, rng, losses, progress);
  }

  // Held-out evaluation of f† (never trained on these trajectories).
  backbone->eval();
  ik->eval();
  {
    torch::NoGradGuard no_grad;
    std::vector<std::int64_t> va = val_anchors;
    if (va.size() > 2000) va.resize(2000);
    if (!va.empty()) {
      std::vector<std::int64_t> vp(va.size()), labels(va.size());
      for (size_t i = 0; i < va.size(); ++i) {
        vp[i] = va[i] + 1;
        labels[i] = store.actions[va[i]] + 1;
      }
      const auto xa = backbone->forward(Gather(store, va, 0), Gather(store, va, 1));
      const auto xp = backbone->forward(Gather(store, vp, 0), Gather(store, vp, 1));
      const auto pred = ik->forward(xa, xp).argmax(1);
      const auto lab = torch::from_blob(labels.data(), {static_cast<std::int64_t>(labels.size())}, torch::kInt64);
      summary.val_action_accuracy = pred.eq(lab).to(torch::kFloat32).mean().item<double>();
      summary.val_connected_recall = pred.ne(0).to(torch::kFloat32).mean().item<double>();
      // Random pairs: shift by a third of the set (different places, almost surely).
      const auto far = ik->forward(xa, torch::roll(xp, {static_cast<std::int64_t>(va.size() / 3 + 1)}, {0})).argmax(1);
      summary.val_negative_accuracy = far.eq(0).to(torch::kFloat32).mean().item<double>();
      summary.val_pairs = static_cast<std::int64_t>(va.size());
    }
    // How often d_h orders frames of a run of 9 as dead reckoning does (what rank_weight trains),
    // over runs that do not overlap.
    constexpr int kRankLength = 9;
    std::vector<std::int64_t> starts;
    for (const auto s0 : SnippetStarts(store, val_anchors, kRankLength))
      if (starts.empty() || s0 >= starts.back() + kRankLength) starts.push_back(s0);
    if (starts.size() > 200) starts.resize(200);
    const SnippetTriples t = RankTriples(store, starts, kRankLength, steps);
    if (!t.anchor.empty()) {
      std::vector<std::int64_t> frames;
      for (int p = 0; p < kRankLength; ++p)
        for (const auto s0 : starts) frames.push_back(s0 + p);
      const auto [d_near, d_far] =
          TripleDistances(backbone->forward(Gather(store, frames, 0), Gather(store, frames, 1)), t);
      summary.val_rank_agreement = d_near.lt(d_far).to(torch::kFloat32).mean().item<double>();
      summary.val_rank_triples = static_cast<std::int64_t>(t.anchor.size());
    }
  }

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

  summary.steps = o.steps;
  summary.first_loss = HeadMean(losses, 20);
  summary.final_loss = TailMean(losses, 20);
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return summary;
}

}  // namespace o4a::learn
