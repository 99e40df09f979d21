// Where O4A's decisions go wrong: runs the navigator of a bundle on sampled episodes and, at
// every decision, asks the ground truth which free action brings the robot nearest to the goal
// (steps to go: geodesic / forward step + the turns to face the path's next corner). Reports how
// often that action is chosen by p+ over f's candidates, by p+ over the true next views (the
// simulator peeks at each action's outcome: f taken out of the question), and by the whole
// potential (what the repulsor changes). With a graph, also by the graph's own d_G to the goal
// (each true next view and the goal localised to their nearest node by d_h): what a p+ that
// fitted that graph perfectly would choose.
//
// Two switches replace a learned part with the truth, to see what limits navigation:
// f=true makes the candidates the true next views (the simulator peeks at each action), and
// p=oracle makes p+ the true steps to go of the training frame nearest in d_h (times the
// model's step distance, so the repulsor's m_r keeps its meaning); p=position drops the turns from
// it (a potential blind to heading, as a graph that joins frames side by side teaches p+);
// p=graph makes p+ the graph's own d_G from the nearest node to the goal's nearest node — a p+
// that fitted its graph perfectly (needs graph=); p=graph_turns adds the turns that face the point
// of that node's graph path 0.5 m on, by the nodes' true poses (needs graph= and data=): what
// heading-aware labels would add; p=graph_headings adds instead the turns p+'s heading-aware labels
// count (train_geodesic.turn_weight = 1: the path followed by its edges' actions, no pose).
//
// usage: o4a_navigation_decisions BUNDLE MAP EPISODES_PER_BIN [graph=GRAPH.h5] [data=DATA.h5]
//        [f=true] [p=oracle|position|graph|graph_turns|graph_headings] [key=value ...]
//        (the nodes: BUNDLE/embeddings.h5; one environment)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "o4a/core/config.h"
#include "o4a/core/connectivity_graph.h"
#include "o4a/core/dataset.h"
#include "o4a/core/embeddings_file.h"
#include "o4a/learn/models.h"
#include "o4a/navigator/latent_model.h"
#include "o4a/navigator/navigator.h"
#include "o4a/sim/episode_sampler.h"
#include "o4a/sim/map_loader.h"
#include "o4a/sim/simulator.h"
#include "../learn/src/heading_labels.h"  // internal: p+'s heading-aware labels
#include "run_reporting_errors.h"

namespace {

using o4a::Action;

constexpr Action kCandidates[3] = {Action::kForward, Action::kRotateLeft, Action::kRotateRight};

// Decisions of one bin: how many, and how many agree with the ground truth, per chooser.
struct Tally {
  long decisions = 0, truth_forward = 0, chosen_forward = 0;
  long by_f = 0, by_true_next = 0, by_true_next_forward = 0, by_graph = 0, by_total = 0, repulsor_flips = 0;
  long episodes = 0, successes = 0;
  void Add(const Tally& t) {
    decisions += t.decisions, truth_forward += t.truth_forward, chosen_forward += t.chosen_forward;
    by_f += t.by_f, by_true_next += t.by_true_next, by_true_next_forward += t.by_true_next_forward;
    by_graph += t.by_graph, by_total += t.by_total, repulsor_flips += t.repulsor_flips;
    episodes += t.episodes, successes += t.successes;
  }
};

// Steps still to go from `p`: the geodesic in forward steps plus the turns that face the
// path's next corner.
double StepsToGo(const o4a::sim::Simulator& sim, const o4a::Pose2& p, const o4a::Point2& goal, bool turns = true) {
  const auto& o = sim.world().options();
  const double d = sim.GeodesicDistance(p.position(), goal);
  if (d < 1e-6 || !turns) return d / o.forward_step_m;
  const o4a::Point2 w = sim.NextWaypoint(p.position(), goal);
  const double bearing = std::atan2(w.y - p.y, w.x - p.x);
  return d / o.forward_step_m + std::abs(o4a::WrapAngle(bearing - p.theta)) / o4a::DegToRad(o.rotate_step_deg);
}

std::int32_t Nearest(const std::vector<float>& nodes, int dim, const float* x) {
  std::int32_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t n = 0; n * dim < nodes.size(); ++n) {
    double d = 0;
    for (int i = 0; i < dim; ++i) d += (nodes[n * dim + i] - x[i]) * (nodes[n * dim + i] - x[i]);
    if (d < best_d) best_d = d, best = static_cast<std::int32_t>(n);
  }
  return best;
}

// The bundle's model with f and/or p+ replaced by the ground truth of the current episode.
class ProbedModel : public o4a::nav::LatentModel {
 public:
  ProbedModel(std::shared_ptr<const o4a::nav::LatentModel> base, const o4a::sim::Simulator* env, bool true_f,
              const std::vector<float>* nodes, const std::vector<o4a::Pose2>* node_poses, bool turns)
      : base_(std::move(base)), env_(env), peek_(env->world()), true_f_(true_f), nodes_(nodes), poses_(node_poses),
        turns_(turns) {}
  void SetGoal(const o4a::Point2& goal) { goal_ = goal; }
  // p=graph: every node's d_G to the goal's node (unreachable nodes cost twice the furthest).
  void SetGraphDistances(const std::vector<float>* to_goal,
                         const o4a::ConnectivityGraph* forward = nullptr) {
    to_goal_ = to_goal;
    forward_ = forward;
    unreachable_ = 0;
    for (float v : *to_goal)
      if (std::isfinite(v)) unreachable_ = std::max(unreachable_, 2 * v);
  }
  int dim() const override { return base_->dim(); }
  o4a::nav::Embedding Embed(const o4a::Image& f, const o4a::Image& b) const override { return base_->Embed(f, b); }
  void Forward(const o4a::nav::Embedding& x, const std::vector<std::int8_t>& actions,
               std::vector<float>* out) const override {
    if (!true_f_) return base_->Forward(x, actions, out);
    out->clear();
    for (auto a : actions) {
      peek_.Teleport(env_->TruePose());
      peek_.Step(static_cast<Action>(a));
      const o4a::Observation o = peek_.Observe();
      const auto next = base_->Embed(o.front, o.back);
      out->insert(out->end(), next.begin(), next.end());
    }
  }
  void Attractor(const float* xs, int count, const o4a::nav::Embedding& goal, float* out) const override {
    if (to_goal_) {
      for (int k = 0; k < count; ++k) {
        const std::int32_t u = Nearest(*nodes_, dim(), xs + k * dim());
        const float d = (*to_goal_)[u];
        out[k] = std::isfinite(d) ? d : unreachable_;
        if (forward_ && std::isfinite(d))
          out[k] += static_cast<float>(TurnsToFacePath(u) * base_->StepDistance());
      }
      return;
    }
    if (!poses_) return base_->Attractor(xs, count, goal, out);
    for (int k = 0; k < count; ++k)
      out[k] = static_cast<float>(StepsToGo(peek_, (*poses_)[Nearest(*nodes_, dim(), xs + k * dim())], goal_, turns_) *
                                  base_->StepDistance());
  }
  std::vector<float> IkLogits(const o4a::nav::Embedding& x, const o4a::nav::Embedding& y) const override {
    return base_->IkLogits(x, y);
  }
  double StepDistance() const override { return base_->StepDistance(); }

 private:
  std::shared_ptr<const o4a::nav::LatentModel> base_;
  const o4a::sim::Simulator* env_;
  mutable o4a::sim::Simulator peek_;
  bool true_f_;
  const std::vector<float>* nodes_;
  const std::vector<o4a::Pose2>* poses_;
  bool turns_;
  o4a::Point2 goal_;
  // p=graph_turns: the turns (by the node poses) that face the graph path's point 0.5 m on.
  double TurnsToFacePath(std::int32_t u) const {
    const auto& g = *forward_;
    const o4a::Pose2& a = (*poses_)[u];
    std::int32_t w = u;
    for (int hop = 0; hop < 30; ++hop) {
      const std::int64_t edge = g.NextEdgeTowards(*to_goal_, w);  // w's next edge on its shortest path to the goal
      if (edge < 0) break;
      w = g.targets()[edge];
      const o4a::Pose2& b = (*poses_)[w];
      if (o4a::Distance(a.position(), b.position()) >= 0.5) {
        const double bearing = std::atan2(b.y - a.y, b.x - a.x);
        const double turn = o4a::DegToRad(peek_.world().options().rotate_step_deg);
        return std::abs(o4a::WrapAngle(bearing - a.theta)) / turn;
      }
    }
    return 0.0;
  }
  const o4a::ConnectivityGraph* forward_ = nullptr;
  const std::vector<float>* to_goal_ = nullptr;
  float unreachable_ = 0;
};

int ArgMin(const double* v, const bool* free, int n) {
  int best = -1;
  for (int k = 0; k < n; ++k)
    if (free[k] && (best < 0 || v[k] < v[best])) best = k;
  return best;
}

int Run(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr,
                 "usage: %s BUNDLE MAP EPISODES_PER_BIN [graph=G.h5] [data=D.h5] [f=true]\n"
                 "       [p=oracle|position|graph|graph_turns|graph_headings] [key=value ...]\n",
                 argv[0]);
    return 2;
  }
  const std::string source = O4A_SOURCE_DIR;
  const std::shared_ptr<const o4a::learn::Models> models = o4a::learn::Models::Load(argv[1]);
  const int per_bin = std::atoi(argv[3]);
  if (per_bin < 1) {
    std::fprintf(stderr, "EPISODES_PER_BIN must be a positive integer, got '%s'\n", argv[3]);
    return 2;
  }
  o4a::Config config = o4a::Config::FromString(models->info().config_yaml, std::string(argv[1]) + "/bundle.yaml");
  config.AddMissing(o4a::Config::Load(source + "/configs/demo.yaml"), "nav");
  std::unique_ptr<o4a::ConnectivityGraph> reversed;
  std::vector<o4a::Pose2> node_poses;
  bool true_f = false, oracle_p = false, turns = true, graph_p = false, graph_turns = false, headings = false;
  std::unique_ptr<o4a::ConnectivityGraph> forward;
  for (int i = 4; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("graph=", 0) == 0) {
      forward = std::make_unique<o4a::ConnectivityGraph>(o4a::ReadGraphH5(a.substr(6)));
      reversed = std::make_unique<o4a::ConnectivityGraph>(forward->Reversed());
    }
    else if (a.rfind("data=", 0) == 0) node_poses = o4a::DatasetReader::Open(a.substr(5)).GroundTruthPoses(0);
    else if (a == "f=true") true_f = true;
    else if (a == "p=graph") graph_p = true;
    else if (a == "p=graph_turns") graph_p = graph_turns = true;
    else if (a == "p=graph_headings") graph_p = headings = true;
    else if (a == "p=oracle" || a == "p=position") oracle_p = true, turns = a == "p=oracle";
    else config.Set(a);
  }
  if ((oracle_p || graph_turns) && node_poses.empty()) {
    std::fprintf(stderr,
                 "p=oracle, p=position and p=graph_turns need data=DATA.h5 (the poses of the bundle's "
                 "training frames)\n");
    return 2;
  }
  if (graph_p && !reversed) {
    std::fprintf(stderr, "p=graph, p=graph_turns and p=graph_headings need graph=GRAPH.h5\n");
    return 2;
  }
  const std::vector<float> nodes =
      reversed || oracle_p ? o4a::ReadEmbeddings(std::string(argv[1]) + "/embeddings.h5").values : std::vector<float>();
  const o4a::sim::World world(o4a::sim::ResolveMap(argv[2], source + "/maps"),
                              o4a::sim::SimulatorOptions::FromConfig(config), argv[2]);
  o4a::sim::Simulator env(world), peek(world);
  const auto probed = std::make_shared<ProbedModel>(o4a::nav::MakeModelsLatent(models, world.map().name()), &env,
                                                    true_f, &nodes, oracle_p || graph_turns ? &node_poses : nullptr,
                                                    turns);
  std::shared_ptr<const o4a::nav::LatentModel> latent = probed;
  const auto options = o4a::nav::NavigatorOptions::FromConfig(config);
  o4a::sim::EpisodeSamplerOptions so;
  so.episodes_per_bin = per_bin;
  const auto set = o4a::sim::SampleEpisodes(world, so, 1000);

  std::map<std::string, Tally> tallies;
  for (const auto& episode : set.episodes) {
    Tally& t = tallies[set.bins[episode.bin].name];
    o4a::nav::Navigator navigator(latent, options);
    probed->SetGoal(episode.goal.position());
    env.Teleport(episode.goal);
    const o4a::Observation goal_view = env.Observe();
    const o4a::nav::Embedding goal = latent->Embed(goal_view.front, goal_view.back);
    navigator.Reset(goal_view.front, goal_view.back);
    env.Teleport(episode.start);
    std::vector<float> to_goal =
        reversed ? reversed->Dijkstra(Nearest(nodes, latent->dim(), goal.data())) : std::vector<float>();
    if (headings) {
      o4a::learn::HeadingLabelOptions ho;
      ho.turn_cost = latent->StepDistance();
      ho.steps = {world.options().forward_step_m, o4a::DegToRad(world.options().rotate_step_deg)};
      o4a::learn::AddTurnsTowardsGoal(*forward, ho, &to_goal);
    }
    if (graph_p) probed->SetGraphDistances(&to_goal, graph_turns ? forward.get() : nullptr);
    bool success = false;
    for (int step = 0; step < 500; ++step) {
      const o4a::Observation obs = env.Observe();
      const o4a::nav::Decision d = navigator.Act(obs);
      if (d.action == Action::kStop) {
        success = o4a::Distance(env.TruePose().position(), episode.goal.position()) <= 1.0;
        break;
      }
      if (d.candidates.size() == 3) {
        double truth[3], by_f[3], by_next[3], by_graph[3], total[3];
        bool free[3];
        std::vector<float> next(3 * latent->dim());
        for (int k = 0; k < 3; ++k) {
          free[k] = !d.candidates[k].collides;
          peek.Teleport(env.TruePose());
          peek.Step(kCandidates[k]);
          truth[k] = StepsToGo(peek, peek.TruePose(), episode.goal.position());
          const o4a::Observation o = peek.Observe();
          const auto x = latent->Embed(o.front, o.back);
          std::copy(x.begin(), x.end(), next.begin() + k * latent->dim());
          by_graph[k] = reversed ? to_goal[Nearest(nodes, latent->dim(), x.data())] : 0.0;
          by_f[k] = d.candidates[k].attractor;
          total[k] = d.candidates[k].total;
        }
        std::vector<float> p(3);
        latent->Attractor(next.data(), 3, goal, p.data());
        for (int k = 0; k < 3; ++k) by_next[k] = p[k];
        const int best = ArgMin(truth, free, 3);
        if (best >= 0) {
          auto agrees = [&](int k) { return k >= 0 && truth[k] <= truth[best] + 1e-6; };
          const int chosen = ArgMin(total, free, 3);
          ++t.decisions;
          t.truth_forward += best == 0;
          t.chosen_forward += chosen == 0;
          t.by_f += agrees(ArgMin(by_f, free, 3));
          t.by_true_next += agrees(ArgMin(by_next, free, 3));
          t.by_true_next_forward += best == 0 && agrees(ArgMin(by_next, free, 3));
          t.by_graph += agrees(ArgMin(by_graph, free, 3));
          t.by_total += agrees(chosen);
          t.repulsor_flips += chosen != ArgMin(by_f, free, 3);
        }
      }
      env.Step(d.action);
    }
    ++t.episodes;
    t.successes += success;
  }
  Tally all;
  std::printf("| bin | episodes | SR | decisions | truth FORWARD | chosen FORWARD | p+ through f agrees | p+ on the true "
              "next views agrees (truth FORWARD) | graph d_G agrees | potential agrees | repulsor changed |\n"
              "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  auto row = [&](const std::string& name, const Tally& t) {
    const double n = std::max(1L, t.decisions);
    const double by_graph = reversed ? t.by_graph / n : std::nan("");
    std::printf("| %s | %ld | %.3f | %ld | %.3f | %.3f | %.3f | %.3f (%.3f) | %.3f | %.3f | %.3f |\n", name.c_str(),
                t.episodes, double(t.successes) / std::max(1L, t.episodes), t.decisions, t.truth_forward / n,
                t.chosen_forward / n, t.by_f / n, t.by_true_next / n,
                double(t.by_true_next_forward) / std::max(1L, t.truth_forward), by_graph, t.by_total / n,
                t.repulsor_flips / n);
  };
  for (const auto& bin : set.bins) {
    row(bin.name, tallies[bin.name]);
    all.Add(tallies[bin.name]);
  }
  row("overall", all);
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return o4a::bench::RunReportingErrors(Run, argc, argv); }
