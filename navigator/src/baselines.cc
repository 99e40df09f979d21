#include "o4a/navigator/baselines.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "o4a/core/errors.h"
#include "o4a/navigator/lattice_search.h"
#include "o4a/navigator/potential.h"

namespace o4a::nav {
namespace {

std::vector<Action> FreeMotions(const CollisionChecker& c, const LaserScan& scan) {
  std::vector<Action> out;
  if (!c.ForwardBlocked(scan)) out.push_back(Action::kForward);
  out.push_back(Action::kRotateLeft);
  out.push_back(Action::kRotateRight);
  return out;
}

Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> NodeMatrix(
    const PlanGraph& p) {
  return {p.nodes.data(), p.graph->num_nodes(), p.dim};
}

Action RandomOf(const std::vector<Action>& free, Rng* rng) {
  return free[static_cast<std::size_t>(rng->UniformInt(free.size()))];
}

std::vector<double> Softmax(const std::vector<float>& logits) {
  const float m = *std::max_element(logits.begin(), logits.end());
  std::vector<double> p(logits.size());
  double s = 0;
  for (std::size_t i = 0; i < logits.size(); ++i) s += p[i] = std::exp(static_cast<double>(logits[i] - m));
  for (auto& v : p) v /= s;
  return p;
}

// The shortest path's next corner, past any closer than a map cell: from a cell's centre the
// simulator's geodesic can name the point itself (the heading to it, atan2(0, 0), is east).
Point2 NextCorner(const Environment& env, const Point2& from, const Point2& goal) {
  constexpr double kNear = 0.05;
  Point2 w = env.NextWaypoint(from, goal);
  for (int guard = 0; guard < 4 && Distance(w, from) < kNear && Distance(w, goal) > 1e-9; ++guard) {
    const Point2 on = env.NextWaypoint(w, goal);
    if (Distance(on, w) < 1e-9) return goal;  // no way on from there either: head for the goal
    w = on;
  }
  return w;
}

}  // namespace

RandomPolicy::RandomPolicy(std::uint64_t seed, double stop_radius_m, CollisionChecker::Options collision)
    : rng_(seed), stop_radius_m_(stop_radius_m), collision_(collision) {}

void RandomPolicy::Reset(const Observation&, const EpisodeContext& context) {
  O4A_CHECK(context.env != nullptr, "the random agent's oracle stop needs the ground truth");
  context_ = context;
}

Decision RandomPolicy::Act(const Observation& observation) {
  Decision d;
  d.goal_distance =
      context_.env->GeodesicDistance(context_.env->TruePose().position(), context_.goal.position());
  if (d.goal_distance <= stop_radius_m_) {
    d.action = Action::kStop;
    d.status = NavStatus::kReached;
    d.why = "oracle stop";
    return d;
  }
  const auto free = FreeMotions(collision_, observation.scan);
  d.action = RandomOf(free, &rng_);
  d.why = "random";
  return d;
}

bool GraphPolicyOptions::IsValid(std::string* why) const {
  if (waypoint_hops < 1 || !(stop_probability > 0 && stop_probability <= 1) ||
      !(reach_probability > 0 && reach_probability <= 1)) {
    if (why) *why = "waypoint_hops must be ≥ 1, stop_probability and reach_probability in (0, 1]";
    return false;
  }
  return true;
}

std::shared_ptr<const PlanGraph> MakePlanGraph(std::shared_ptr<const ConnectivityGraph> graph,
                                               std::vector<float> nodes, int dim,
                                               std::vector<Point2> node_positions) {
  if (graph->num_nodes() == 0) throw InputError("graph", "", "the graph is empty");
  if (nodes.size() != static_cast<std::size_t>(graph->num_nodes()) * dim)
    throw InputError("graph", "nodes",
                     "the node embeddings do not match the graph (" + std::to_string(graph->num_nodes()) +
                         " nodes of dimension " + std::to_string(dim) + " expected)");
  if (!node_positions.empty() && node_positions.size() != static_cast<std::size_t>(graph->num_nodes()))
    throw InputError(
        "graph", "positions",
        "the node positions do not match the graph (" + std::to_string(graph->num_nodes()) + " nodes)");
  auto plan = std::make_shared<PlanGraph>();
  plan->node_positions = std::move(node_positions);
  plan->reversed_hops = graph->Reversed(/*unit_weights=*/true);
  plan->reversed_weighted = graph->Reversed(/*unit_weights=*/false);
  plan->graph = std::move(graph);
  plan->nodes = std::move(nodes);
  plan->dim = dim;
  plan->squared_norms.resize(static_cast<std::size_t>(plan->graph->num_nodes()));
  Eigen::Map<Eigen::VectorXf>(plan->squared_norms.data(), plan->graph->num_nodes()) =
      NodeMatrix(*plan).rowwise().squaredNorm();
  return plan;
}

std::int32_t PlanGraph::NearestNode(const float* x) const { return NearestNodesOfEach(x, 1, 1).front(); }

std::vector<std::int32_t> PlanGraph::NearestNodesOfEach(const float* xs, int count, int k) const {
  const std::int32_t n = graph->num_nodes();
  const auto kept = static_cast<std::size_t>(std::min(std::max(k, 1), n));
  const Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> points(
      xs, count, dim);
  const Eigen::Map<const Eigen::VectorXf> norms(squared_norms.data(), n);
  // ‖node‖² − 2 node·x for every node and point (‖x‖² does not change the order).
  const Eigen::MatrixXf d = (-2.0f * (NodeMatrix(*this) * points.transpose())).colwise() + norms;
  std::vector<std::int32_t> out;
  out.reserve(kept * static_cast<std::size_t>(count));
  std::vector<std::pair<float, std::int32_t>> heap;  // the nearest so far, farthest on top
  for (int c = 0; c < count; ++c) {
    heap.clear();
    for (std::int32_t i = 0; i < n; ++i) {
      const float v = d(i, c);
      if (heap.size() < kept) {
        heap.emplace_back(v, i);
        std::push_heap(heap.begin(), heap.end());
      } else if (v < heap.front().first) {
        std::pop_heap(heap.begin(), heap.end());
        heap.back() = {v, i};
        std::push_heap(heap.begin(), heap.end());
      }
    }
    for (const auto& h : heap) out.push_back(h.second);
  }
  return out;
}

GraphPolicy::GraphPolicy(std::shared_ptr<const LatentModel> model, std::shared_ptr<const PlanGraph> plan,
                         GraphPolicyOptions options, CollisionChecker::Options collision,
                         OraclePolicy::Options controller)
    : model_(std::move(model)), plan_(std::move(plan)), options_(options), collision_(collision) {
  std::string why;
  if (!options_.IsValid(&why)) throw InputError("graph policy options", "", why);
  O4A_CHECK(plan_->nodes.size() == static_cast<std::size_t>(plan_->graph->num_nodes()) * model_->dim(),
            "plan graph built for another embedding size");
  if (options_.oracle_controller &&
      plan_->node_positions.size() != static_cast<std::size_t>(plan_->graph->num_nodes()))
    throw InputError("graph policy options", "oracle_controller",
                     "the oracle controller needs the true position of every graph node (" +
                         std::to_string(plan_->graph->num_nodes()) + "), got " +
                         std::to_string(plan_->node_positions.size()));
  controller.collision = collision;
  controller_ = OraclePolicy(controller);
}

std::int32_t GraphPolicy::Localise(const Embedding& x) const { return plan_->NearestNode(x.data()); }

void GraphPolicy::Reset(const Observation& goal, const EpisodeContext& context) {
  if (options_.oracle_controller) {
    O4A_CHECK(context.env != nullptr, "the oracle controller needs the ground truth");
    controller_.Reset(goal, context);
    context_ = context;
    waypoint_ = -1;
    waypoint_steps_ = 0;
  }
  goal_ = model_->Embed(goal.front, goal.back);
  const std::int32_t g = Localise(goal_);
  // Plan costs to the goal's node.
  to_goal_ = (options_.weighted ? plan_->reversed_weighted : plan_->reversed_hops).Dijkstra(g);
}

Decision GraphPolicy::Act(const Observation& observation) {
  const Embedding x = model_->Embed(observation.front, observation.back);
  for (float v : x)
    if (!std::isfinite(v)) throw NumericalError("the current embedding has NaN/Inf: the backbone is broken");
  Decision d;
  const int dim = model_->dim();
  d.goal_distance = LatentDistance(x.data(), goal_.data(), dim);
  const auto p_goal = Softmax(model_->IkLogits(x, goal_));
  if (1.0 - p_goal[0] >= options_.stop_probability) {
    d.action = Action::kStop;
    d.status = NavStatus::kReached;
    d.why = "f† says the goal is reachable";
    return d;
  }
  const auto free = FreeMotions(collision_, observation.scan);
  // A waypoint the oracle controller still walks to needs no localisation (a search over every node).
  const bool walking = options_.oracle_controller && WalkingToWaypoint();
  std::int32_t u = walking ? waypoint_ : Localise(x);
  if (!std::isfinite(to_goal_[u])) {
    d.action = RandomOf(free, &rng_);
    d.why = "no plan from node " + std::to_string(u) + ": random motion";
    return d;
  }
  if (options_.oracle_controller) {
    Decision step = OracleWaypointStep(observation, u, walking);
    step.goal_distance = d.goal_distance;
    return step;
  }
  // SPTM's waypoint: the furthest node along the plan, within waypoint_hops, that f† calls
  // reachable from here (P(connected) ≥ reach_probability), starting with the node the view localised to.
  const auto node = [&](std::int32_t v) {
    return Embedding(plan_->nodes.data() + static_cast<std::size_t>(v) * dim,
                     plan_->nodes.data() + static_cast<std::size_t>(v + 1) * dim);
  };
  const auto reachable = [&](const std::vector<double>& q) {
    return 1.0 - q[0] >= options_.reach_probability;  // q[0]: NOT_CONNECTED
  };
  std::int32_t waypoint = -1;
  std::vector<double> p = Softmax(model_->IkLogits(x, node(u)));
  if (reachable(p)) waypoint = u;
  for (int hop = 0; hop < options_.waypoint_hops; ++hop) {
    const std::int64_t edge = plan_->graph->NextEdgeTowards(to_goal_, u, !options_.weighted);
    if (edge < 0) break;
    u = plan_->graph->targets()[edge];
    auto q = Softmax(model_->IkLogits(x, node(u)));
    if (reachable(q)) waypoint = u, p = std::move(q);
  }
  if (waypoint < 0) {
    // f† connects the view to none of the plan's first nodes: the agent is lost (a view unlike
    // the data's, whose nearest node is elsewhere); steering towards that node thrashes between
    // two such look-alikes, so explore until a view is recognised.
    d.action = RandomOf(free, &rng_);
    d.why = "not localised (f† connects no plan node): random motion";
    return d;
  }
  u = waypoint;
  d.action = free.front();
  double best = -1;
  for (Action a : free) {
    const double q = p[static_cast<int>(a) + 1];  // class = action id + 1
    if (q > best) best = q, d.action = a;
  }
  d.why = "towards node " + std::to_string(u);
  return d;
}

bool GraphPolicy::WalkingToWaypoint() const {
  constexpr int kWaypointSteps = 40;  // decisions after which a waypoint not reached is given up
  return waypoint_ >= 0 && waypoint_steps_ < kWaypointSteps && !NearNode(waypoint_);
}

bool GraphPolicy::NearNode(std::int32_t v) const {
  return Distance(context_.env->TruePose().position(), plan_->node_positions[v]) <=
         controller_.options().forward_step_m;
}

Decision GraphPolicy::OracleWaypointStep(const Observation& observation, std::int32_t u, bool keep) {
  // waypoint_hops along the plan, and on past nodes already within a step (the plan ends at the
  // goal's node; its costs fall along it, so the walk ends). The waypoint is kept until reached,
  // then the view is localised again (ViNG replans at each waypoint): a view localised to two
  // look-alikes in turn would otherwise turn to and fro.
  std::int32_t w = keep ? waypoint_ : u;
  for (int hops = 0; !keep && (hops < options_.waypoint_hops || NearNode(w)); ++hops) {
    const std::int64_t edge = plan_->graph->NextEdgeTowards(to_goal_, w, !options_.weighted);
    if (edge < 0) break;
    w = plan_->graph->targets()[edge];
  }
  waypoint_steps_ = keep ? waypoint_steps_ + 1 : 0;
  waypoint_ = w;
  Decision d;
  if (NearNode(w)) {  // at the plan's end and f† has not called STOP: look around
    d.action = Action::kRotateRight;
    d.why = "at the goal's node " + std::to_string(w) + ": turning";
    return d;
  }
  d = controller_.SteerTowards(observation, plan_->node_positions[w]);
  d.why = "oracle controller towards node " + std::to_string(w);
  return d;
}

void OraclePolicy::Reset(const Observation&, const EpisodeContext& context) {
  O4A_CHECK(context.env != nullptr, "the oracle needs the ground truth");
  context_ = context;
  detour_ = false;
  blocked_headings_.clear();
  forward_issued_ = false;
  lattice_path_.clear();
}

Decision OraclePolicy::Act(const Observation& observation) {
  const Pose2 pose = context_.env->TruePose();
  const Point2 goal = context_.goal.position();
  const double to_go = context_.env->GeodesicDistance(pose.position(), goal);
  Decision d;
  // At the goal, or facing it nearer than half a step: a step would only move away from it.
  if (to_go > options_.stop_radius_m) {
    d = SteerTowards(observation, goal);
    if (d.action != Action::kForward || Distance(pose.position(), goal) >= 0.5 * options_.forward_step_m) {
      d.goal_distance = to_go;
      return d;
    }
  }
  d.action = Action::kStop;
  d.status = NavStatus::kReached;
  d.goal_distance = to_go;
  d.why = "at the goal";
  return d;
}

Decision OraclePolicy::Forward(const char* why) {
  forward_issued_ = true;
  forward_from_ = context_.env->TruePose();
  Decision d;
  d.action = Action::kForward;
  d.why = why;
  return d;
}

Decision OraclePolicy::SteerTowards(const Observation& observation, const Point2& goal) {
  const Environment& env = *context_.env;
  const Pose2 pose = env.TruePose();
  // A FORWARD that did not move hit a wall the box let through (the disc is wider than it).
  const bool bumped = forward_issued_ && Distance(pose.position(), forward_from_.position()) < 1e-9 &&
                      std::abs(WrapAngle(pose.theta - forward_from_.theta)) < 1e-9;
  forward_issued_ = false;
  // Where the environment can probe, a FORWARD the disc would not survive is blocked too.
  const std::optional<bool> free = ForwardFreeAt(env, collision_, pose);
  const bool blocked = bumped || (free ? !*free : collision_.ForwardBlocked(observation.scan));
  if (!lattice_path_.empty() && Distance(lattice_target_, goal) < 1e-9) {
    const Action next = lattice_path_.back();
    if (next != Action::kForward || !blocked) {
      lattice_path_.pop_back();
      if (next == Action::kForward) return Forward("lattice path");
      Decision d;
      d.action = next;
      d.why = "lattice path";
      return d;
    }
  }
  lattice_path_.clear();  // walked, for another target, or the box disagrees with the search's scans
  Decision d;
  // Turn towards the next corner of the shortest path; walk when facing it within half a turn step.
  const Point2 w = NextCorner(env, pose.position(), goal);
  const double error = WrapAngle(std::atan2(w.y - pose.y, w.x - pose.x) - pose.theta);
  const double half = 0.5 * DegToRad(options_.rotate_step_deg);
  // Headings found blocked here (forgotten once the agent moves), so detours do not cycle.
  if (Distance(pose.position(), blocked_at_) > 1e-6) {
    blocked_headings_.clear();
    blocked_at_ = pose.position();
  }
  if (blocked) blocked_headings_.push_back(pose.theta);
  if (detour_) {  // committed to a detour heading: turn to it, then take one step
    const double e = WrapAngle(detour_heading_ - pose.theta);
    if (std::abs(e) > half + 1e-9) {
      d.action = e > 0 ? Action::kRotateLeft : Action::kRotateRight;
      d.why = "turning to the detour";
      return d;
    }
    detour_ = false;
    if (!blocked) return Forward("detour step");
  }
  if (std::abs(error) <= half + 1e-9 && !blocked) return Forward("shortest path");
  if (!blocked) {
    d.action = error > 0 ? Action::kRotateLeft : Action::kRotateRight;
    d.why = "turning to the path";
    return d;
  }
  return Detour(pose, goal);
}

Decision OraclePolicy::Detour(const Pose2& pose, const Point2& goal) {
  const Environment& env = *context_.env;
  // The quantised heading clips a corner: turn to the free heading whose step lands
  // geodesically closest to the goal. Free: where the environment can probe other poses, by
  // the box and the disc at that heading; else not yet found blocked here.
  const double half = 0.5 * DegToRad(options_.rotate_step_deg);
  const double step = DegToRad(options_.rotate_step_deg);
  const int headings = static_cast<int>(std::lround(2 * kPi / step));
  bool probing = false;  // whether the environment can probe other poses (then the lattice search can run)
  int best_k = 0;
  double best = std::numeric_limits<double>::infinity();
  for (int k = -headings / 2 + 1; k <= headings / 2; ++k) {
    if (k == 0) continue;
    const double h = pose.theta + k * step;
    const std::optional<bool> free = ForwardFreeAt(env, collision_, {pose.x, pose.y, WrapAngle(h)});
    probing |= free.has_value();
    bool blocked = free ? !*free : false;
    if (!free)
      for (double b : blocked_headings_) blocked |= std::abs(WrapAngle(b - h)) < half;
    if (blocked) continue;
    const Point2 q{pose.x + options_.forward_step_m * std::cos(h),
                   pose.y + options_.forward_step_m * std::sin(h)};
    const double g = env.GeodesicDistance(q, goal) + 1e-3 * std::abs(k);
    if (g < best) best = g, best_k = k;
  }
  // No free step nearer the goal: the geodesic threads a gap the box does not pass, and
  // one-step detours would go to and fro. Walk the shortest motions the box lets through to
  // lattice_escape_m nearer (past the gap; all the way, a far goal's search is too large).
  const double here = env.GeodesicDistance(pose.position(), goal);
  if (probing && !(best < here)) {
    LatticeSearchOptions search;
    search.forward_step_m = options_.forward_step_m;
    search.rotate_step_deg = options_.rotate_step_deg;
    const double reach = std::max(options_.stop_radius_m, here - options_.lattice_escape_m);
    const LatticePath path = SearchLatticePath(env, collision_, pose, goal, reach, search);
    if (!path.actions.empty()) {
      detour_ = false;
      lattice_path_.assign(path.actions.rbegin(), path.actions.rend());
      lattice_target_ = goal;
      Decision d;
      d.action = lattice_path_.back();  // a turn: FORWARD is blocked here
      lattice_path_.pop_back();
      d.why = "no free step nearer: a lattice path of " + std::to_string(path.actions.size()) + " motions";
      return d;
    }
  }
  if (best_k == 0) best_k = 1;  // nothing free: turn and look again
  detour_ = true;
  detour_heading_ = WrapAngle(pose.theta + best_k * step);
  Decision d;
  d.action = best_k > 0 ? Action::kRotateLeft : Action::kRotateRight;
  d.why = "forward blocked: turning to a detour";
  return d;
}

}  // namespace o4a::nav
