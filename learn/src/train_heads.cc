#include "o4a/learn/train_heads.h"

#include <ATen/Parallel.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <sstream>

#include "embedding_rows.h"
#include "forward_kinematics.h"
#include "geodesic_regressor.h"
#include "heading_labels.h"
#include "module_io.h"
#include "o4a/core/environment_slice.h"
#include "o4a/core/errors.h"
#include "o4a/core/ik_class.h"
#include "o4a/core/pose.h"
#include "o4a/core/rng.h"
#include "o4a/learn/bundle.h"
#include "o4a/learn/models.h"
#include "o4a/learn/torch_runtime.h"
#include "training_loop.h"

namespace o4a::learn {

std::string HeadTrainSummary::BriefReport() const {
  std::ostringstream s;
  s.precision(4);
  s << module << ": " << steps << " steps"
    << (resumed_at ? " (resumed at " + std::to_string(resumed_at) + ")" : "") << ", loss " << first_loss
    << " -> " << final_loss << ", " << samples << (module == "fk" ? " edges" : " nodes");
  if (module != "fk") s << ", " << components << " component(s)";
  s << ", " << seconds << " s";
  return s.str();
}

namespace {

void CheckInputs(const Embeddings& e, const ConnectivityGraph& g, const BundleInfo& info) {
  if (e.dim != info.model.embedding_dim)
    throw InputError("embeddings", "",
                     "dimension " + std::to_string(e.dim) + " differs from the bundle's " +
                         std::to_string(info.model.embedding_dim));
  if (g.num_nodes() != e.num)
    throw InputError("graph", "",
                     "has " + std::to_string(g.num_nodes()) + " nodes but there are " +
                         std::to_string(e.num) + " embeddings");
}

// Calls keep(edge, action) for every edge with the action f† names for it; an edge f† calls
// NOT_CONNECTED keeps its recorded action if it is a chain edge and is skipped otherwise.
void ForEachIkAction(const Models& models, const Embeddings& e, const std::vector<GraphEdge>& edges,
                     const std::function<void(const GraphEdge&, int)>& keep) {
  std::vector<float> half_a(static_cast<size_t>(e.num) * models.ik_hidden()), half_b(half_a.size());
  models.InverseKinematicsHalves(e.values.data(), static_cast<int>(e.num), half_a.data(), half_b.data());
  const size_t block = 65536;
  std::vector<std::int32_t> bi, bj;
  std::vector<float> logits;
  for (size_t start = 0; start < edges.size(); start += block) {
    const size_t end = std::min(edges.size(), start + block);
    bi.clear();
    bj.clear();
    for (size_t k = start; k < end; ++k) {
      bi.push_back(edges[k].source);
      bj.push_back(edges[k].target);
    }
    logits.resize(bi.size() * kNumIkClasses);
    models.InverseKinematicsLogitsFromHalves(half_a.data(), half_b.data(), bi.data(), bj.data(),
                                             static_cast<int>(bi.size()), logits.data());
    for (size_t k = start; k < end; ++k) {
      const int best = IkArgMax(&logits[(k - start) * kNumIkClasses]);
      if (best != ToInt(IkClass::kNotConnected))
        keep(edges[k], ActionOfIkClass(best));
      else if (edges[k].chain && edges[k].action >= 0)
        keep(edges[k], edges[k].action);
    }
  }
}

}  // namespace

HeadTrainSummary TrainForwardKinematics(const std::string& bundle_dir, const Embeddings& e,
                                        const ConnectivityGraph& g, const FkTrainOptions& o, bool resume,
                                        const ProgressCallback& progress) {
  const auto started = std::chrono::steady_clock::now();
  SetTorchThreads(o.threads);
  TuneAllocatorForTraining();
  auto models = Models::Load(bundle_dir);
  BundleInfo info = models->info();
  CheckInputs(e, g, info);

  // f's training motions: (from, to, action) of every graph edge with f†'s action (co-training),
  // or of the chain edges with their recorded actions.
  std::vector<std::int64_t> src, dst, act;
  const auto keep = [&](const GraphEdge& ed, int action) {
    src.push_back(ed.source);
    dst.push_back(ed.target);
    act.push_back(action);
  };
  if (o.edges == FkEdges::kChain) {
    for (const auto& ed : g.Edges())
      if (ed.chain && ed.action >= 0) keep(ed, ed.action);
  } else {
    ForEachIkAction(*models, e, g.Edges(), keep);
  }
  if (src.empty()) throw InputError("graph", "", "no edge to train the forward kinematics on");

  torch::manual_seed(static_cast<std::int64_t>(o.seed));
  FkNet fk(info.model);
  torch::optim::Adam optimizer(fk->parameters(), torch::optim::AdamOptions(o.learning_rate));
  Rng rng = Rng(o.seed).Derive(streams::kTraining ^ 0xF0F0);
  HeadTrainSummary summary;
  summary.module = "fk";
  summary.samples = static_cast<std::int64_t>(src.size());
  TrainingLoop loop({CheckpointPath(bundle_dir, "fk"), LogPath(bundle_dir, "fk"), "step,loss", o.steps,
                     o.checkpoint_every, o.log_every, "", bundle_dir + "/fk"},
                    {{"fk", fk.get()}}, optimizer);
  loop.Resume(resume, &rng);
  std::vector<std::int64_t> bs(o.batch_size), bd(o.batch_size), ba(o.batch_size);
  loop.Run(
      [&](int, bool log_due) {
        for (int k = 0; k < o.batch_size; ++k) {
          const size_t pick = rng.UniformInt(src.size());
          bs[k] = src[pick];
          bd[k] = dst[pick];
          ba[k] = act[pick];
        }
        const auto pred =
            fk->forward(EmbeddingRows(e, bs), torch::from_blob(ba.data(), {o.batch_size}, torch::kInt64));
        const auto loss = torch::mse_loss(pred, EmbeddingRows(e, bd));
        return Descend(optimizer, loss, log_due);
      },
      rng, progress);
  SaveModule(fk, ForwardKinematicsPath(bundle_dir));
  info.has_fk = true;
  WriteBundleInfo(bundle_dir, info);
  loop.Summarise(started, &summary);
  return summary;
}

std::vector<HeadTrainSummary> TrainGeodesic(const std::string& bundle_dir, const Embeddings& e,
                                            const ConnectivityGraph& g, const GeodesicTrainOptions& o,
                                            bool resume, const ProgressCallback& progress) {
  SetTorchThreads(o.threads);
  TuneAllocatorForTraining();
  BundleInfo info = ReadBundleInfo(bundle_dir, BundleCheck::kTrustFiles);
  CheckInputs(e, g, info);
  // The distances p+ learns: d_G on the graph as built (the paper) or with its motion closures
  // weighed as o4a_graph's attractor weighs them.
  ConnectivityGraph reweighted;
  if (o.motion_closure_factor != 1.0) reweighted = g.WithMotionClosuresWeighed(o.motion_closure_factor);
  const ConnectivityGraph& labels = o.motion_closure_factor != 1.0 ? reweighted : g;
  std::int32_t n_components = 0;
  const auto component = g.WeakComponents(&n_components);
  HeadingLabelOptions heading;
  heading.turn_cost = o.turn_weight * info.step_distance;
  heading.lookahead_m = o.turn_lookahead_m;
  heading.steps = {o.forward_step_m, DegToRad(o.rotate_step_deg)};
  if (o.turn_weight > 0 && !(info.step_distance > 0))
    throw InputError(
        bundle_dir + "/bundle.yaml", "step_distance",
        "is missing: train_geodesic.turn_weight counts turns in steps of d_h (run o4a train ik first)");
  const bool bfloat16 = UseBFloat16(o.precision, "train_geodesic.precision");
  std::vector<HeadTrainSummary> out;
  const int n_env = static_cast<int>(e.env_names.size());
  for (int env = 0; env < n_env; ++env) {
    const auto started = std::chrono::steady_clock::now();
    const std::string& name = e.env_names[env];
    const NodeRange range = EnvironmentRange(e, static_cast<std::size_t>(env));
    const std::int64_t begin = range.begin, end = range.end;
    HeadTrainSummary summary;
    summary.module = "geodesic/" + name;
    summary.samples = end - begin;
    {
      std::vector<std::int32_t> seen;
      for (std::int64_t i = begin; i < end; ++i)
        if (std::find(seen.begin(), seen.end(), component[i]) == seen.end()) seen.push_back(component[i]);
      summary.components = static_cast<int>(seen.size());
    }
    torch::manual_seed(static_cast<std::int64_t>(o.seed + env));
    GeodesicNet net(info.model);
    torch::optim::Adam optimizer(net->parameters(), torch::optim::AdamOptions(o.learning_rate));
    Rng rng = Rng(o.seed).Derive(streams::kTraining ^ (0x6E0 + env));
    // Sources are re-drawn every resample_every steps from a stream of their own keyed
    // by the round, so a resumed run rebuilds exactly the sources it had. Every other one is
    // a goal: Dijkstra on the reversed graph gives every node's distance *to* it, so the
    // first argument — the candidate waypoint when navigating — sees every node, not only the
    // few sources of a round.
    const ConnectivityGraph reversed = labels.Reversed();
    std::vector<std::int64_t> sources;
    std::vector<std::vector<float>> dist;
    int round = -1;
    auto resample = [&](int r) {
      Rng pick =
          Rng(o.seed + static_cast<std::uint64_t>(env)).Derive(0x5042ULL + static_cast<std::uint64_t>(r));
      sources.clear();
      for (int s = 0; s < o.sources; ++s)
        sources.push_back(
            begin + static_cast<std::int64_t>(pick.UniformInt(static_cast<std::uint64_t>(end - begin))));
      // The round's Dijkstras on every core (each source's labels depend on it alone): on the
      // recipe's graphs they are about a sixth of this stage's CPU time.
      dist.assign(sources.size(), {});
      at::parallel_for(0, static_cast<std::int64_t>(sources.size()), 1,
                       [&](std::int64_t first, std::int64_t last) {
                         for (std::int64_t s = first; s < last; ++s) {
                           const auto src = static_cast<std::int32_t>(sources[s]);
                           auto d = (s % 2 ? reversed : labels).Dijkstra(src);
                           if (s % 2)
                             AddTurnsTowardsGoal(labels, heading, &d);
                           else
                             AddTurnsFromSource(reversed, src, heading, &d);
                           dist[s].assign(d.begin() + begin, d.begin() + end);
                         }
                       });
      round = r;
    };
    // The regression scale: the mean finite distance from the first round's sources
    // (deterministic, so a resumed run sets the same value before loading its weights).
    resample(0);
    {
      double sum = 0;
      std::int64_t count = 0;
      for (const auto& d : dist)
        for (float v : d)
          if (std::isfinite(v)) {
            sum += v;
            ++count;
          }
      torch::NoGradGuard no_grad;
      net->scale.fill_(count > 0 && sum > 0 ? static_cast<float>(sum / count) : 1.0f);
    }
    TrainingLoop loop(
        {CheckpointPath(bundle_dir, "geodesic_" + name), LogPath(bundle_dir, "geodesic_" + name), "step,loss",
         o.steps, o.checkpoint_every, o.log_every, name, bundle_dir + "/" + summary.module},
        {{"geodesic", net.get()}}, optimizer);
    loop.Resume(resume, &rng);
    // A pair is (node, source) or (source, node): the batch's codes are the nodes' and the
    // round's sources', each source's computed once (otherwise once per pair: a third more of
    // p+'s arithmetic).
    std::vector<std::int64_t> nodes(o.batch_size), source_of(o.batch_size);
    std::vector<float> target(o.batch_size), sign(o.batch_size);
    const float scale = net->scale.item<float>();
    loop.Run(
        [&](int step, bool log_due) {
          if ((step - 1) / o.resample_every != round) resample((step - 1) / o.resample_every);
          for (int k = 0; k < o.batch_size; ++k) {
            // Only connected pairs: rejection over targets.
            for (int attempt = 0; attempt < 32; ++attempt) {
              const size_t s = rng.UniformInt(sources.size());
              const std::int64_t t =
                  static_cast<std::int64_t>(rng.UniformInt(static_cast<std::uint64_t>(end - begin)));
              if (std::isfinite(dist[s][t]) || attempt == 31) {
                // Odd sources are goals (see resample): the pair is (node, goal).
                nodes[k] = std::isfinite(dist[s][t]) ? begin + t : sources[s];  // else the trivial pair
                source_of[k] = static_cast<std::int64_t>(s);
                sign[k] = s % 2 ? 1.0f : -1.0f;  // g(x_t) − g(x_s) = ±(g(source) − g(node))
                target[k] = std::isfinite(dist[s][t]) ? dist[s][t] : 0.0f;
                break;
              }
            }
          }
          const auto pred = [&] {
            const BFloat16Autocast autocast(bfloat16);
            const auto source_codes =
                net->Code(EmbeddingRows(e, sources)).index_select(0, RowIndex(source_of));
            const auto node_codes = net->Code(EmbeddingRows(e, nodes));
            const auto signs =
                torch::from_blob(sign.data(), {o.batch_size, 1}).to(source_codes.scalar_type());
            return net->FromCodeDifference(signs * (source_codes - node_codes)).to(torch::kFloat32);
          }();
          // Eq. 3's squared error, measured in units of the scale for a well-conditioned loss, or
          // relative to the label (plus a tenth of the scale, so that a pair at one node stays finite).
          const auto label = torch::from_blob(target.data(), {o.batch_size}).clone();
          const auto loss = o.relative_error ? (((pred - label) / (label + 0.1f * scale)).square().mean())
                                             : torch::mse_loss(pred / scale, label / scale);
          return Descend(optimizer, loss, log_due);
        },
        rng, progress);
    SaveModule(net, GeodesicPath(bundle_dir, name));
    if (std::find(info.geodesic_envs.begin(), info.geodesic_envs.end(), name) == info.geodesic_envs.end())
      info.geodesic_envs.push_back(name);
    WriteBundleInfo(bundle_dir, info);
    loop.Summarise(started, &summary);
    out.push_back(summary);
  }
  return out;
}

}  // namespace o4a::learn
