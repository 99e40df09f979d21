#include "o4a/learn/graph_builder.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <sstream>

#include "closure_verification.h"
#include "latent_neighbours.h"
#include "o4a/core/environment_slice.h"
#include "o4a/core/errors.h"
#include "o4a/core/ik_class.h"
#include "o4a/core/pose.h"
#include "o4a/learn/models.h"
#include "o4a/learn/torch_runtime.h"

namespace o4a::learn {

std::string GraphBuildSummary::BriefReport() const {
  std::ostringstream s;
  if (candidates == "reused") {
    s << "f†'s closures reused";
  } else {
    s << candidates << " candidates";
    if (candidates == "radius") s << " (radius " << radius << ")";
    s << ": " << pairs_scored << " pairs scored";
  }
  if (bfloat16) s << " (bfloat16; " << pairs_rescored << " near ties again in float32)";
  s << ", " << chain_edges << " chain + " << closure_edges << " loop-closure edges";
  if (odometry_checked)
    s << " (" << registered_trajectory_pairs << " trajectory pairs registered"
      << (cycle_inconsistent_pairs
              ? ", " + std::to_string(cycle_inconsistent_pairs) + " more dropped by the cycle check"
              : "")
      << (placed_trajectories ? ", " + std::to_string(placed_trajectories) + " trajectories placed by them"
                              : "")
      << "; left out: " << inconsistent_closures << " against the odometry, " << unregistered_left_out
      << (placed_trajectories ? " between unplaced trajectories" : " between unregistered trajectories")
      << "; kept unchecked: " << unregistered_kept << ")";
  s << ", " << components << " weak component(s), " << seconds << " s";
  return s.str();
}

namespace {

// Pairs whose two best logits are closer than this in bfloat16 are scored again in float32, so
// that the graph is float32's: the demo's graphs at N = 2,000, 5,000 and 20,000 come out edge for
// edge (BENCHMARKS.md, "Graph build speed"); a test holds it.
constexpr float kRecheckGap = 1.0f;

float TopTwoGap(const float* l) {
  float first = -INFINITY, second = -INFINITY;
  for (int c = 0; c < kNumIkClasses; ++c) {
    if (l[c] > first) {
      second = first;
      first = l[c];
    } else if (l[c] > second) {
      second = l[c];
    }
  }
  return first - second;
}

// f†'s logits of the pairs (i[k], j[k]); in bfloat16, the near ties again in float32.
// Returns how many pairs were scored twice.
std::int64_t ScorePairs(const Models& models, const std::vector<float>& half_a,
                        const std::vector<float>& half_b, const std::vector<std::int32_t>& i,
                        const std::vector<std::int32_t>& j, bool bfloat16, std::vector<float>* logits) {
  const int count = static_cast<int>(i.size());
  logits->resize(static_cast<size_t>(count) * kNumIkClasses);
  using P = Models::Precision;
  models.InverseKinematicsLogitsFromHalves(half_a.data(), half_b.data(), i.data(), j.data(), count,
                                           logits->data(), bfloat16 ? P::kBFloat16 : P::kFloat32);
  if (!bfloat16) return 0;
  std::vector<int> ties;
  for (int k = 0; k < count; ++k)
    if (TopTwoGap(&(*logits)[k * kNumIkClasses]) < kRecheckGap) ties.push_back(k);
  if (ties.empty()) return 0;
  std::vector<std::int32_t> ti(ties.size()), tj(ties.size());
  for (size_t t = 0; t < ties.size(); ++t) {
    ti[t] = i[ties[t]];
    tj[t] = j[ties[t]];
  }
  std::vector<float> exact(ties.size() * kNumIkClasses);
  models.InverseKinematicsLogitsFromHalves(half_a.data(), half_b.data(), ti.data(), tj.data(),
                                           static_cast<int>(ties.size()), exact.data(), P::kFloat32);
  for (size_t t = 0; t < ties.size(); ++t)
    std::copy_n(&exact[t * kNumIkClasses], kNumIkClasses, &(*logits)[ties[t] * kNumIkClasses]);
  return static_cast<std::int64_t>(ties.size());
}

}  // namespace

Embeddings EmbedDataset(const Models& models, const DatasetReader& data, const ProgressCallback& progress) {
  Embeddings e;
  e.dim = models.dim();
  e.num = data.TotalFrames();
  e.values.resize(static_cast<size_t>(e.num * e.dim));
  const auto& m = models.info().model;
  std::vector<std::uint8_t> front, back;
  const std::int64_t frame = static_cast<std::int64_t>(m.image_height) * m.image_width * 3;
  std::int64_t done = 0;
  for (int env = 0; env < static_cast<int>(data.environments().size()); ++env) {
    const auto& info = data.environments()[env];
    if (info.image_width != m.image_width || info.image_height != m.image_height)
      throw InputError(data.path(), "/envs/" + info.name, "image size differs from the bundle's model");
    e.env_names.push_back(info.name);
    e.env_offsets.push_back(done);
    const std::int64_t n = data.NumFrames(env);
    for (std::int64_t b = 0; b < n; b += 256) {
      const std::int64_t count = std::min<std::int64_t>(256, n - b);
      front.resize(static_cast<size_t>(count * frame));
      back.resize(static_cast<size_t>(count * frame));
      data.ReadFrames(env, b, count, front.data(), back.data());
      models.Embed(front.data(), back.data(), static_cast<int>(count), e.values.data() + (done + b) * e.dim);
      if (progress) progress(done + b + count, e.num, "");
    }
    done += n;
  }
  e.env_offsets.push_back(done);
  return e;
}

double MedianStepDistance(const Embeddings& e, const DatasetReader& data) {
  if (e.num != data.TotalFrames())
    throw InputError(data.path(), "",
                     "has " + std::to_string(data.TotalFrames()) + " frames but there are " +
                         std::to_string(e.num) + " embeddings");
  std::vector<double> d;
  for (int env = 0; env < static_cast<int>(data.environments().size()); ++env) {
    const std::int64_t offset = data.GlobalOffset(env);
    const auto actions = data.Actions(env);
    for (std::int64_t t = 0; t + 1 < static_cast<std::int64_t>(actions.size()); ++t) {
      if (actions[t] < 0) continue;
      const float* a = e.row(offset + t);
      const float* b = e.row(offset + t + 1);
      double s = 0;
      for (std::int64_t k = 0; k < e.dim; ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
      d.push_back(std::sqrt(s));
    }
  }
  if (d.empty())
    throw InputError(data.path(), "action", "no consecutive frames to measure the step distance on");
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d[d.size() / 2];
}

namespace {

// The graph of the chain edges and the closures the odometry check keeps among `scored`, with the
// weights o asks for. The check sees the closures in the graph's order (by source, then target;
// one per pair, none where a chain edge is), whichever order they were scored in: the modes of
// the registration sample their candidates by position, so a graph checked again (RecheckGraph)
// comes out edge for edge as built.
ConnectivityGraph CheckedGraph(const ConnectivityGraph& scored, const Embeddings& e,
                               const DatasetReader& data, const GraphBuildOptions& o,
                               std::chrono::steady_clock::time_point started, GraphBuildSummary s,
                               GraphBuildSummary* summary) {
  std::vector<GraphEdge> edges, closures;
  for (const GraphEdge& edge : scored.Edges()) (edge.chain ? edges : closures).push_back(edge);
  s.chain_edges = static_cast<std::int64_t>(edges.size());
  if (o.odometry_check_m <= 0) {
    edges.insert(edges.end(), closures.begin(), closures.end());
  } else {
    const StepSizes sizes = StepSizesOf(data);
    const OdometryCheck check{o.odometry_check_m,     DegToRad(o.odometry_check_deg),
                              o.registration_support, o.keep_unregistered,
                              o.cycle_check,          o.join_pieces,
                              o.refine_placement};
    const auto checked = KeepOdometryConsistentClosures(
        closures, CutForDeadReckoning(LoadChains(data), o.dead_reckoning_span), sizes, check);
    s.odometry_checked = true;
    s.inconsistent_closures = checked.inconsistent;
    (o.keep_unregistered ? s.unregistered_kept : s.unregistered_left_out) = checked.unregistered;
    s.registered_trajectory_pairs = checked.registered_pairs;
    s.cycle_inconsistent_pairs = checked.cycle_inconsistent_pairs;
    s.placed_trajectories = checked.placed_trajectories;
    edges.insert(edges.end(), checked.kept.begin(), checked.kept.end());
    if (o.weights == EdgeWeights::kMetric) {
      // Metres travelled, one step forward counting as the median d_h of one action (so p+ and
      // the navigator's thresholds keep the paper's scale): the chain's steps (turns on the spot
      // are free), a closure's registered displacement (unregistered ones kept keep d_h).
      const double step = MedianStepDistance(e, data);
      const auto forward = static_cast<std::int8_t>(Action::kForward);
      for (std::int64_t k = 0; k < s.chain_edges; ++k)
        edges[k].weight = edges[k].action == forward ? static_cast<float>(step) : 0.0f;
      for (size_t k = 0; k < checked.kept.size(); ++k)
        if (const auto& m = checked.motion[k])
          edges[s.chain_edges + k].weight =
              static_cast<float>(step * std::hypot(m->x, m->y) / sizes.forward_m);
    }
  }
  ConnectivityGraph graph(static_cast<std::int32_t>(e.num), std::move(edges));
  s.closure_edges = graph.num_edges() - graph.num_chain_edges();
  graph.WeakComponents(&s.components);
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (summary) *summary = s;
  return graph;
}

}  // namespace

ConnectivityGraph BuildGraph(const Models& models, const Embeddings& e, const DatasetReader& data,
                             const GraphBuildOptions& o, double margin_pos, double margin_neg,
                             const ProgressCallback& progress, GraphBuildSummary* summary) {
  std::string why;
  O4A_CHECK(o.IsValid(&why), why);
  if (e.num != data.TotalFrames() || e.dim != models.dim())
    throw InputError("embeddings", "",
                     "the embeddings (" + std::to_string(e.num) + " x " + std::to_string(e.dim) +
                         ") do not match the dataset's " + std::to_string(data.TotalFrames()) +
                         " frames and the bundle's dimension " + std::to_string(models.dim()));
  const auto started = std::chrono::steady_clock::now();
  SetTorchThreads(o.threads);
  SetBlasThreads(o.threads);   // scoring is one large GEMM per layer and batch
  TuneAllocatorForTraining();  // the scoring batches are large, fixed-size allocations
  GraphBuildSummary s;
  s.candidates = Name(o.candidates);
  s.radius = o.radius > 0 ? o.radius : DefaultCandidateRadius(margin_pos, margin_neg);
  std::vector<GraphEdge> edges;
  auto dist = [&](std::int64_t i, std::int64_t j) {
    double d = 0;
    for (std::int64_t k = 0; k < e.dim; ++k) {
      const double t = e.row(i)[k] - e.row(j)[k];
      d += t * t;
    }
    return static_cast<float>(std::sqrt(d));
  };
  // Chain edges E_o, forced in with their recorded actions.
  for (int env = 0; env < static_cast<int>(data.environments().size()); ++env) {
    const std::int64_t off = data.GlobalOffset(env);
    const auto actions = data.Actions(env);
    for (const auto& span : data.Trajectories(env))
      for (std::int64_t t = span.begin; t + 1 < span.begin + span.length; ++t)
        edges.push_back({static_cast<std::int32_t>(off + t), static_cast<std::int32_t>(off + t + 1),
                         dist(off + t, off + t + 1), actions[t], true});
  }

  // Candidate pairs (i, j), scored in batches with f†.
  // f†'s first layer splits as W·[xi, xj] + b = (Wa xi + b) + Wb xj: computed once per node.
  std::vector<float> half_a(static_cast<size_t>(e.num) * models.ik_hidden()), half_b(half_a.size());
  models.InverseKinematicsHalves(e.values.data(), static_cast<int>(e.num), half_a.data(), half_b.data());
  std::vector<std::int32_t> cand_i, cand_j;
  std::vector<float> logits;
  std::int64_t work_done = 0;
  const std::int64_t work_total = e.num;
  const bool bfloat16 = UseBFloat16(o.scoring, "graph.scoring");
  s.bfloat16 = bfloat16;
  auto flush = [&]() {
    const int count = static_cast<int>(cand_i.size());
    if (count == 0) return;
    s.pairs_rescored += ScorePairs(models, half_a, half_b, cand_i, cand_j, bfloat16, &logits);
    for (int k = 0; k < count; ++k) {
      const int best = IkArgMax(&logits[k * kNumIkClasses]);
      if (best != ToInt(IkClass::kNotConnected))
        edges.push_back({cand_i[k], cand_j[k], dist(cand_i[k], cand_j[k]),
                         static_cast<std::int8_t>(ActionOfIkClass(best)), false});
    }
    s.pairs_scored += count;
    cand_i.clear();
    cand_j.clear();
  };
  auto add = [&](std::int64_t i, std::int64_t j) {
    cand_i.push_back(static_cast<std::int32_t>(i));
    cand_j.push_back(static_cast<std::int32_t>(j));
    if (static_cast<int>(cand_i.size()) >= o.batch_pairs) flush();
  };
  for (size_t env = 0; env + 1 < e.env_offsets.size(); ++env) {
    const NodeRange range = EnvironmentRange(e, env);
    const std::int64_t begin = range.begin, end = range.end;
    if (o.candidates == GraphCandidates::kExhaustive) {
      for (std::int64_t i = begin; i < end; ++i) {
        for (std::int64_t j = begin; j < end; ++j)
          if (j != i) add(i, j);
        if (progress) progress(++work_done, work_total, "");
      }
    } else {
      ForEachPairWithin(e, begin, end, s.radius, add, [&](std::int64_t) {
        if (progress) progress(++work_done, work_total, "");
      });
    }
  }
  flush();
  return CheckedGraph(ConnectivityGraph(static_cast<std::int32_t>(e.num), std::move(edges)), e, data, o,
                      started, s, summary);
}

ConnectivityGraph RecheckGraph(const ConnectivityGraph& scored, const std::string& scored_name,
                               const Embeddings& e, const DatasetReader& data, const GraphBuildOptions& o,
                               GraphBuildSummary* summary) {
  std::string why;
  O4A_CHECK(o.IsValid(&why), why);
  if (scored.num_nodes() != data.TotalFrames() || e.num != data.TotalFrames())
    throw InputError(scored_name, "num_nodes",
                     std::to_string(scored.num_nodes()) + " nodes, " + std::to_string(e.num) +
                         " embeddings: not a graph of " + data.path() + "'s " +
                         std::to_string(data.TotalFrames()) + " frames");
  const auto started = std::chrono::steady_clock::now();
  GraphBuildSummary s;
  s.candidates = "reused";
  std::int64_t recorded = 0;
  for (int env = 0; env < static_cast<int>(data.environments().size()); ++env)
    for (const auto& span : data.Trajectories(env)) recorded += std::max<std::int64_t>(0, span.length - 1);
  if (scored.num_chain_edges() != recorded)
    throw InputError(scored_name, "chain",
                     std::to_string(scored.num_chain_edges()) + " chain edges where " + data.path() +
                         " records " + std::to_string(recorded) + " steps: not that dataset's graph");
  return CheckedGraph(scored, e, data, o, started, s, summary);
}

}  // namespace o4a::learn
