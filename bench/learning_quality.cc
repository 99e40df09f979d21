// Test-side quality report of a trained pipeline against ground truth (issue 3 targets):
//   learning_quality DATA.h5 BUNDLE GRAPH.h5 [HELDOUT.h5]
// prints JSON: loop-closure precision of E_p (poses ≤ 0.25 m and ≤ 15° apart, with a
// small tolerance), f†'s action accuracy and the Spearman correlation of p+ with the true
// geodesic distance on random frame pairs of HELDOUT.h5 (a dataset collected with another
// seed, never trained on; DATA.h5 when absent). learn/ never sees poses; only this does.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "o4a/core/connectivity_graph.h"
#include "o4a/core/dataset.h"
#include "o4a/core/rng.h"
#include "o4a/core/statistics.h"
#include "o4a/learn/models.h"
#include "o4a/sim/map_loader.h"
#include "o4a/sim/simulator.h"
#include "run_reporting_errors.h"


int Run(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s DATA.h5 BUNDLE GRAPH.h5 [HELDOUT.h5]\n", argv[0]);
    return 2;
  }
  const std::string maps_dir = std::string(O4A_SOURCE_DIR) + "/maps";
  const auto data = o4a::DatasetReader::Open(argv[1]);
  const auto models = o4a::learn::Models::Load(argv[2]);
  const auto graph = o4a::ReadGraphH5(argv[3]);
  std::vector<o4a::Pose2> poses;
  for (int e = 0; e < static_cast<int>(data.environments().size()); ++e) {
    const auto p = data.GroundTruthPoses(e);
    poses.insert(poses.end(), p.begin(), p.end());
  }
  // Loop closures: edges beyond the chain.
  std::int64_t closures = 0, true_closures = 0;
  const double max_d = 0.25 + 0.05, max_a = o4a::DegToRad(15.0 + 2.0);
  for (const auto& e : graph.Edges()) {
    if (e.chain) continue;
    ++closures;
    const auto &a = poses[e.source], &b = poses[e.target];
    if (o4a::Distance(a.position(), b.position()) <= max_d && std::abs(o4a::WrapAngle(a.theta - b.theta)) <= max_a)
      ++true_closures;
  }
  std::printf("{\n  \"closure_edges\": %lld,\n  \"closure_precision\": %.4f", static_cast<long long>(closures),
              closures ? static_cast<double>(true_closures) / closures : 0.0);
  // f† and p+ on held-out frames: embedded here with h.
  const auto held = o4a::DatasetReader::Open(argc > 4 ? argv[4] : argv[1]);
  const auto& m = models->info().model;
  for (int env = 0; env < static_cast<int>(held.environments().size()); ++env) {
    const auto& info = held.environments()[env];
    const std::int64_t n = std::min<std::int64_t>(held.NumFrames(env), 4000);
    const std::int64_t frame = static_cast<std::int64_t>(m.image_height) * m.image_width * 3;
    std::vector<std::uint8_t> front(n * frame), back(n * frame);
    held.ReadFrames(env, 0, n, front.data(), back.data());
    std::vector<float> x(n * models->dim());
    for (std::int64_t b = 0; b < n; b += 256) {
      const int c = static_cast<int>(std::min<std::int64_t>(256, n - b));
      models->Embed(front.data() + b * frame, back.data() + b * frame, c, x.data() + b * models->dim());
    }
    const auto hp = held.GroundTruthPoses(env);
    const auto actions = held.Actions(env);
    std::int64_t correct = 0, rejected = 0, total = 0;
    std::int64_t confusion[5][5] = {};  // [recorded class][f†'s class]
    for (std::int64_t t = 0; t + 1 < n; ++t) {
      if (actions[t] < 0) continue;
      float logits[5];
      models->InverseKinematicsLogits(&x[t * models->dim()], &x[(t + 1) * models->dim()], 1, logits);
      const int best = static_cast<int>(std::max_element(logits, logits + 5) - logits);
      correct += best == actions[t] + 1;
      rejected += best == 0;
      ++confusion[actions[t] + 1][best];
      ++total;
    }
    // Rows: the recorded action (FORWARD, LEFT, RIGHT); columns: f†'s class (NC, STOP, F, L, R).
    std::printf(",\n  \"ik_confusion_%s\": [", info.name.c_str());
    for (int r = 2; r < 5; ++r) {
      std::printf("%s[", r > 2 ? ", " : "");
      for (int c = 0; c < 5; ++c)
        std::printf("%s%lld", c ? ", " : "", static_cast<long long>(confusion[r][c]));
      std::printf("]");
    }
    std::printf("]");
    std::printf(",\n  \"ik_action_accuracy_%s\": %.4f", info.name.c_str(), total ? double(correct) / total : 0.0);
    // Of the errors, those where f† calls consecutive frames NOT_CONNECTED (the rest: a wrong action).
    std::printf(",\n  \"ik_consecutive_rejected_%s\": %.4f", info.name.c_str(), total ? double(rejected) / total : 0.0);
    // f: how much nearer f(x_t, a_t) lands to x_{t+1} than x_t itself is (1 = no better than
    // staying put), and how far apart the LEFT and RIGHT predictions are, per step length.
    if (models->has_fk()) {
      const int dim = models->dim();
      std::vector<double> ratio, spread;
      std::vector<float> next(dim), left(dim), right(dim);
      for (std::int64_t t = 0; t + 1 < n; ++t) {
        if (actions[t] < 1) continue;  // FORWARD, LEFT, RIGHT
        const float* xt = &x[t * dim];
        const float* xn = &x[(t + 1) * dim];
        const std::int8_t a = actions[t], l = 2, r = 3;
        models->ForwardKinematics(xt, &a, 1, next.data());
        models->ForwardKinematics(xt, &l, 1, left.data());
        models->ForwardKinematics(xt, &r, 1, right.data());
        double e = 0, step = 0, lr = 0;
        for (int k = 0; k < dim; ++k) {
          e += (next[k] - xn[k]) * (next[k] - xn[k]);
          step += (xt[k] - xn[k]) * (xt[k] - xn[k]);
          lr += (left[k] - right[k]) * (left[k] - right[k]);
        }
        if (step > 0) {
          ratio.push_back(std::sqrt(e / step));
          spread.push_back(std::sqrt(lr / step));
        }
      }
      std::printf(",\n  \"fk_error_per_step_median_%s\": %.4f,\n  \"fk_left_right_spread_per_step_median_%s\": %.4f",
                  info.name.c_str(), o4a::Quantile(ratio, 0.5), info.name.c_str(), o4a::Quantile(spread, 0.5));
    }
    const int g = models->GeodesicIndex(info.name);
    if (g < 0) continue;
    const o4a::sim::World world(o4a::sim::ResolveMap(info.map_spec, maps_dir), o4a::sim::SimulatorOptions{}, info.map_spec);
    o4a::Rng rng(7);
    std::vector<double> predicted, truth;
    for (int k = 0; k < 2000; ++k) {
      const std::int64_t s = static_cast<std::int64_t>(rng.UniformInt(n)), t = static_cast<std::int64_t>(rng.UniformInt(n));
      const double d = world.oracle().Distance(hp[s].position(), hp[t].position());
      if (!std::isfinite(d)) continue;
      float p = 0;
      models->Geodesic(g, &x[s * models->dim()], &x[t * models->dim()], 1, &p);
      predicted.push_back(p);
      truth.push_back(d);
    }
    std::printf(",\n  \"geodesic_spearman_%s\": %.4f", info.name.c_str(), o4a::SpearmanRho(predicted, truth));
    // What greedy navigation needs: after a step forward that brings the robot clearly nearer
    // to (or further from) a goal frame, does p+ fall (or rise)? On the observed next frame and
    // on f's prediction of it; 0.5 is a coin.
    int agree = 0, agree_f = 0, steps = 0;
    const int dim = models->dim();
    std::vector<float> next(dim);
    for (int k = 0; k < 20000 && steps < 2000; ++k) {
      const std::int64_t t = static_cast<std::int64_t>(rng.UniformInt(n - 1)), goal = static_cast<std::int64_t>(rng.UniformInt(n));
      if (actions[t] != 1) continue;
      const double before = world.oracle().Distance(hp[t].position(), hp[goal].position());
      const double after = world.oracle().Distance(hp[t + 1].position(), hp[goal].position());
      if (!std::isfinite(before) || !std::isfinite(after) || std::abs(after - before) < 0.15) continue;
      float p_now = 0, p_next = 0;
      models->Geodesic(g, &x[t * dim], &x[goal * dim], 1, &p_now);
      models->Geodesic(g, &x[(t + 1) * dim], &x[goal * dim], 1, &p_next);
      agree += (p_next < p_now) == (after < before);
      if (models->has_fk()) {
        const std::int8_t forward = 1;
        float p_f = 0;
        models->ForwardKinematics(&x[t * dim], &forward, 1, next.data());
        models->Geodesic(g, next.data(), &x[goal * dim], 1, &p_f);
        agree_f += (p_f < p_now) == (after < before);
      }
      ++steps;
    }
    std::printf(",\n  \"geodesic_step_agreement_%s\": %.4f", info.name.c_str(), steps ? double(agree) / steps : 0.0);
    if (models->has_fk())
      std::printf(",\n  \"geodesic_step_agreement_through_f_%s\": %.4f", info.name.c_str(),
                  steps ? double(agree_f) / steps : 0.0);
  }
  std::printf("\n}\n");
  return 0;
}

int main(int argc, char** argv) { return o4a::bench::RunReportingErrors(Run, argc, argv); }
