#pragma once
// The baselines of the paper's Table I (§IV-B), on the same backbone and collision checking:
// a random agent with an oracle stop, graph planners in the style of SPTM (unweighted graph)
// and ViNG (graph weighted by d_h) steering with f† — or, as the paper ran ViNG, walked between
// waypoints by the ground truth — and the ground-truth shortest-path follower that defines
// SPL = 1. The ablations of O4A are Navigator options.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "o4a/core/collision_checker.h"
#include "o4a/core/connectivity_graph.h"
#include "o4a/core/rng.h"
#include "o4a/navigator/latent_model.h"
#include "o4a/navigator/policy.h"

namespace o4a::nav {

// Uniform over the collision-free motions; STOP when the ground truth says the goal is
// within `stop_radius_m` (the oracle stop of the paper's random baseline).
class RandomPolicy : public Policy {
 public:
  RandomPolicy(std::uint64_t seed, double stop_radius_m = 1.0, CollisionChecker::Options collision = {});
  std::string name() const override { return "random"; }
  void Reset(const Observation& goal, const EpisodeContext& context) override;
  Decision Act(const Observation& observation) override;

 private:
  Rng rng_;
  double stop_radius_m_;
  CollisionChecker collision_;
  EpisodeContext context_;
};

struct GraphPolicyOptions {
  bool weighted = false;  // false: SPTM (hop counts); true: ViNG (d_h weights)
  // The paper's ViNG (§IV-B: "an oracle Habitat controller"): the true shortest path walks to the
  // waypoint node's true position instead of f†'s motion; needs PlanGraph::node_positions.
  bool oracle_controller = false;
  int waypoint_hops =
      3;  // steer to the furthest node within this many hops along the plan f† calls reachable
  double stop_probability = 0.5;  // STOP when f†(x, x_g) says "connected" with this probability
  // A node counts as reachable (localised to, steered to) when f† says "connected" this surely;
  // with none reachable the agent is lost and moves at random.
  double reach_probability = 0.95;
  bool IsValid(std::string* why) const;
};

// What the graph planners share across episodes: the graph, its node embeddings, and the
// graph turned around (plans *to* a goal node are one Dijkstra on it), built once.
struct PlanGraph {
  std::shared_ptr<const ConnectivityGraph> graph;
  std::vector<float> nodes;  // num_nodes × dim embeddings
  int dim = 0;
  std::vector<float> squared_norms;     // ‖node‖², for the nearest-node searches
  ConnectivityGraph reversed_hops;      // SPTM: unit weights
  ConnectivityGraph reversed_weighted;  // ViNG: d_h weights
  std::vector<Point2> node_positions;   // ground truth, for the oracle controller only (else empty)
  std::int32_t NearestNode(const float* x) const;  // by d_h
  // The k nearest nodes (any order) of each of `count` points, row after row: one matrix
  // product over the nodes for all of them, then a k-sized selection per point.
  std::vector<std::int32_t> NearestNodesOfEach(const float* xs, int count, int k) const;
};
// InputError when the embeddings (or the positions, when given) do not match the graph or the graph is empty.
std::shared_ptr<const PlanGraph> MakePlanGraph(std::shared_ptr<const ConnectivityGraph> graph,
                                               std::vector<float> nodes, int dim,
                                               std::vector<Point2> node_positions = {});

// Follows the true shortest path: turns towards the path's next corner and walks when facing
// it; when the laser says the quantised heading would clip a corner, turns to the free heading
// whose step lands geodesically closest (free: by probes of the other headings where the
// environment can probe other poses, else not yet found blocked here). Where no free step gets
// nearer, the geodesic, planned for the agent's disc, threads a gap the box never passes and
// one-step detours would cycle: with probes it walks the shortest path of its own motions that
// the box lets through to lattice_escape_m nearer (SearchLatticePath). STOPs within
// `stop_radius_m`. Reads the ground truth of the episode context.
class OraclePolicy : public Policy {
 public:
  struct Options {
    double forward_step_m = 0.25;
    double rotate_step_deg = 15.0;
    double stop_radius_m = 0.2;
    double lattice_escape_m = 2.0;  // how much nearer by the geodesic a lattice path leads
    CollisionChecker::Options collision;
  };

  explicit OraclePolicy(Options options) : options_(options), collision_(options.collision) {}
  OraclePolicy() : OraclePolicy(Options{}) {}
  std::string name() const override { return "oracle"; }
  const Options& options() const { return options_; }
  void Reset(const Observation& goal, const EpisodeContext& context) override;
  Decision Act(const Observation& observation) override;
  // One step of the true shortest path towards `target`, never STOP: the oracle's own walk, and
  // the paper's ViNG's controller between waypoints. Needs a Reset with the ground truth first.
  Decision SteerTowards(const Observation& observation, const Point2& target);

 private:
  Options options_;
  CollisionChecker collision_;
  EpisodeContext context_;
  Decision Forward(const char* why);
  Decision Detour(const Pose2& pose, const Point2& target);

  bool detour_ = false;
  double detour_heading_ = 0.0;
  std::vector<double> blocked_headings_;
  Point2 blocked_at_;
  bool forward_issued_ = false;  // the last decision was FORWARD, from `forward_from_`
  Pose2 forward_from_;
  std::vector<Action> lattice_path_;  // what remains of it, the next motion last
  Point2 lattice_target_;
};

// Localise to the nearest graph node by d_h, plan to the goal's node by Dijkstra, steer to a
// waypoint along the plan (the furthest f† calls reachable, as SPTM) with f†'s most likely motion;
// when f† reaches none of the plan's first nodes (a view unlike the data's), move at random.
// With the oracle controller the waypoint is the node waypoint_hops along the plan (past nodes
// already within a step of the agent), walked to by the ground truth until reached, then chosen
// again from where the view localises; STOP stays f†'s.
class GraphPolicy : public Policy {
 public:
  // `controller`: the oracle controller's step sizes (its collision box is `collision`).
  GraphPolicy(std::shared_ptr<const LatentModel> model, std::shared_ptr<const PlanGraph> plan,
              GraphPolicyOptions options, CollisionChecker::Options collision = {},
              OraclePolicy::Options controller = {});
  std::string name() const override {
    return std::string(options_.weighted ? "ving" : "sptm") + (options_.oracle_controller ? "_oracle" : "");
  }
  void Reset(const Observation& goal, const EpisodeContext& context) override;
  Decision Act(const Observation& observation) override;
  std::int32_t Localise(const Embedding& x) const;

 private:
  // `keep`: walk on to the current waypoint (u is it); else choose one along the plan from node u.
  Decision OracleWaypointStep(const Observation& observation, std::int32_t u, bool keep);
  bool WalkingToWaypoint() const;       // the oracle controller's waypoint: kept, not reached yet
  bool NearNode(std::int32_t v) const;  // the agent within a step of node v (the ground truth)

  std::shared_ptr<const LatentModel> model_;
  std::shared_ptr<const PlanGraph> plan_;
  GraphPolicyOptions options_;
  CollisionChecker collision_;
  Embedding goal_;
  std::vector<float> to_goal_;  // plan cost from every node to the goal's node
  Rng rng_{7};
  OraclePolicy controller_;  // the oracle controller's walk (unused with f† steering)
  EpisodeContext context_;
  std::int32_t waypoint_ = -1;  // the oracle controller's node, kept until reached
  int waypoint_steps_ = 0;      // decisions spent walking to it
};

}  // namespace o4a::nav
