#pragma once
// The O4A navigator (paper Algorithm 1): embed the current views; candidate waypoints f(x, a)
// for every collision-free action; potential P = p+(x', x_g) + Σ_b max(0, m_r − d_h(x', b));
// take the argmin; remember the state in the buffer B; STOP when d_h(x, x_g) < thresh.
// Usable from a robot's own loop: it needs views, a laser scan and a model, no simulator.
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "o4a/core/collision_checker.h"
#include "o4a/navigator/latent_model.h"
#include "o4a/navigator/policy.h"
#include "o4a/navigator/potential.h"

namespace o4a {
class Config;
}

namespace o4a::nav {

// The unit of m_r and thresh (nav.distance_unit): see NavigatorOptions::distance_unit.
enum class DistanceUnit { kMargin, kStep };

struct NavigatorOptions {
  int buffer_size = 500;         // |B| (paper §IV-A)
  double repulsor_radius = 2.5;  // m_r (paper §IV-A)
  double stop_threshold = 3.5;   // STOP when d_h(x, x_g) < thresh (paper §IV-A)
  // The unit of m_r and thresh: margin takes them as d_h (the paper, whose h puts one action
  // at m+); step as multiples of the model's step distance over m+, which is the same for a
  // converged h and follows the scale an h trained briefly actually learned.
  DistanceUnit distance_unit = DistanceUnit::kMargin;
  double margin_pos = 1.0;  // m+ the bundle was trained with (train_local.margin_pos)
  bool buffer_predicted =
      false;  // B holds the chosen f(x, a) (authors' code) instead of visited x (Algorithm 1)
  bool stop_on_ik_connected = false;  // also STOP when f† says (x, x_g) is connected (authors' code)
  // Also STOP within thresh of the goal seen the other way round: its two views swapped between
  // the cameras, embedded by Reset (o4a's addition; success asks for the place, not the heading).
  bool stop_on_reversed_goal = false;
  // Within thresh, take up to this many steps to a free waypoint f(x, a) nearer the goal in d_h
  // by stop_descent_margin (same unit as thresh) before the STOP (o4a's addition; 0 = the paper).
  int stop_descent_steps = 0;
  double stop_descent_margin = 0.25;
  double attractor_weight = 1.0;
  double repulsor_weight = 1.0;
  bool attractor = true;   // off: the "without p+" ablation
  bool repulsor = true;    // off: the "without p−" ablation
  int blocked_after = 24;  // FORWARD blocked this many decisions in a row (a full turn): kBlocked
  CollisionChecker::Options collision;
  bool IsValid(std::string* why) const;
  // What m_r and thresh are multiplied by for a model whose one action is `step_distance`
  // in d_h: 1 in margin units, step_distance / m+ in step units (InputError when unknown, 0).
  double DistanceScale(double step_distance) const;
  // nav.* keys of the config (configs/demo.yaml); InputError on bad values.
  static NavigatorOptions FromConfig(const Config& config);
};

// The potential's terms as the navigator weighs them (Eq. 5): the collision mask, p+ to `goal`
// and the repulsors around `buffer` with radius m_r in d_h (after distance_unit). The terms
// read `goal` and `buffer` when they score, so both must outlive them.
std::vector<std::unique_ptr<PotentialTerm>> MakePotentialTerms(const LatentModel& model,
                                                               const Embedding& goal,
                                                               const std::deque<Embedding>& buffer,
                                                               double repulsor_radius,
                                                               const NavigatorOptions& options);

class Navigator : public Policy {
 public:
  Navigator(std::shared_ptr<const LatentModel> model, NavigatorOptions options, std::string name = "o4a");

  std::string name() const override { return name_; }
  void Reset(const Observation& goal, const EpisodeContext& context) override;
  // The robot API: views + scan in, an action and its reasons out.
  void Reset(const Image& goal_front, const Image& goal_back);
  Decision Act(const Observation& observation) override;
  Decision Act(const Image& front, const Image& back, const LaserScan& scan);
  // One decision from an embedding (benchmarks and tests skip the backbone this way).
  Decision Decide(const Embedding& x, bool forward_blocked);
  void ResetWithGoalEmbedding(const Embedding& goal);

  const std::deque<Embedding>& buffer() const { return buffer_; }
  const NavigatorOptions& options() const { return options_; }
  // m_r and thresh in d_h, after distance_unit.
  double repulsor_radius() const { return repulsor_radius_; }
  double stop_threshold() const { return stop_threshold_; }

 private:
  void Remember(const Embedding& x);          // push to B, dropping the oldest beyond |B|
  double GoalDistance(const float* x) const;  // d_h to the goal, or to it reversed when nearer
  double GoalDistance(const float* x, double to_goal) const;  // the same, d_h to the goal given
  CandidateBatch Candidates(const Embedding& x, bool forward_blocked) const;  // f(x, a) for every action

  std::shared_ptr<const LatentModel> model_;
  NavigatorOptions options_;
  double repulsor_radius_ = 0, stop_threshold_ = 0, stop_descent_margin_ = 0;
  std::string name_;
  CollisionChecker collision_;
  Embedding goal_;
  Embedding reversed_goal_;  // h(goal back, goal front) with stop_on_reversed_goal; empty otherwise
  std::deque<Embedding> buffer_;
  std::vector<std::unique_ptr<PotentialTerm>> terms_;
  int blocked_streak_ = 0;
  int descent_steps_ = 0;  // steps taken within thresh this episode
};

}  // namespace o4a::nav
