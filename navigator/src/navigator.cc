#include "o4a/navigator/navigator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "o4a/core/config.h"
#include "o4a/core/errors.h"

namespace o4a::nav {

const char* NavStatusName(NavStatus s) {
  switch (s) {
    case NavStatus::kRunning:
      return "running";
    case NavStatus::kReached:
      return "reached";
    case NavStatus::kTimeout:
      return "timeout";
    case NavStatus::kBlocked:
      return "blocked";
  }
  return "?";
}

bool NavigatorOptions::IsValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (buffer_size < 0) return fail("nav.buffer_size must be ≥ 0");
  if (!(repulsor_radius > 0)) return fail("nav.repulsor_radius must be positive");
  if (!(stop_threshold >= 0)) return fail("nav.stop_threshold must be ≥ 0");
  if (!(attractor_weight >= 0) || !(repulsor_weight >= 0)) return fail("nav weights must be ≥ 0");
  if (!attractor && !repulsor) return fail("at least one of nav.attractor and nav.repulsor must be on");
  if (blocked_after < 1) return fail("nav.blocked_after must be ≥ 1");
  if (stop_descent_steps < 0) return fail("nav.stop_descent_steps must be ≥ 0");
  if (!(stop_descent_margin >= 0)) return fail("nav.stop_descent_margin must be ≥ 0");
  if (!(margin_pos > 0)) return fail("train_local.margin_pos must be positive");
  return collision.IsValid(why);
}

double NavigatorOptions::DistanceScale(double step_distance) const {
  if (distance_unit == DistanceUnit::kMargin) return 1.0;
  if (!(step_distance > 0) || !std::isfinite(step_distance))
    throw InputError(
        "bundle", "step_distance",
        "nav.distance_unit is step but the model has no recorded step distance (retrain with `o4a train "
        "all`, or run `o4a train ik`; or set nav.distance_unit=margin)");
  return step_distance / margin_pos;
}

NavigatorOptions NavigatorOptions::FromConfig(const Config& c) {
  NavigatorOptions o;
  o.buffer_size = static_cast<int>(c.GetInt("nav.buffer_size", o.buffer_size));
  o.repulsor_radius = c.GetDouble("nav.repulsor_radius", o.repulsor_radius);
  o.stop_threshold = c.GetDouble("nav.stop_threshold", o.stop_threshold);
  const std::string unit = c.GetString("nav.distance_unit", "margin");
  if (unit != "margin" && unit != "step")
    throw InputError(c.source(), "nav.distance_unit", "must be margin or step, got '" + unit + "'");
  o.distance_unit = unit == "step" ? DistanceUnit::kStep : DistanceUnit::kMargin;
  o.margin_pos = c.GetDouble("train_local.margin_pos", o.margin_pos);
  const std::string buffer = c.GetString("nav.buffer", o.buffer_predicted ? "predicted" : "visited");
  if (buffer != "visited" && buffer != "predicted")
    throw InputError(c.source(), "nav.buffer", "must be visited or predicted, got '" + buffer + "'");
  o.buffer_predicted = buffer == "predicted";
  o.stop_on_ik_connected = c.GetBool("nav.stop_on_ik_connected", o.stop_on_ik_connected);
  o.stop_on_reversed_goal = c.GetBool("nav.stop_on_reversed_goal", o.stop_on_reversed_goal);
  o.stop_descent_steps = static_cast<int>(c.GetInt("nav.stop_descent_steps", o.stop_descent_steps));
  o.stop_descent_margin = c.GetDouble("nav.stop_descent_margin", o.stop_descent_margin);
  o.attractor_weight = c.GetDouble("nav.attractor_weight", o.attractor_weight);
  o.repulsor_weight = c.GetDouble("nav.repulsor_weight", o.repulsor_weight);
  o.attractor = c.GetBool("nav.attractor", o.attractor);
  o.repulsor = c.GetBool("nav.repulsor", o.repulsor);
  o.blocked_after = static_cast<int>(c.GetInt("nav.blocked_after", o.blocked_after));
  o.collision.half_width_m = c.GetDouble("nav.collision_half_width_m", o.collision.half_width_m);
  o.collision.length_m = c.GetDouble("nav.collision_length_m", o.collision.length_m);
  std::string why;
  if (!o.IsValid(&why)) throw InputError(c.source(), "nav", why);
  return o;
}

std::vector<std::unique_ptr<PotentialTerm>> MakePotentialTerms(const LatentModel& model,
                                                               const Embedding& goal,
                                                               const std::deque<Embedding>& buffer,
                                                               double repulsor_radius,
                                                               const NavigatorOptions& options) {
  std::vector<std::unique_ptr<PotentialTerm>> terms;
  terms.push_back(std::make_unique<CollisionMaskTerm>(true));
  terms.push_back(std::make_unique<AttractorTerm>(model, goal, options.attractor_weight, options.attractor));
  terms.push_back(
      std::make_unique<RepulsorTerm>(buffer, repulsor_radius, options.repulsor_weight, options.repulsor));
  return terms;
}

Navigator::Navigator(std::shared_ptr<const LatentModel> model, NavigatorOptions options, std::string name)
    : model_(std::move(model)), options_(options), name_(std::move(name)), collision_(options.collision) {
  std::string why;
  O4A_CHECK(options_.IsValid(&why), why);
  const double unit = options_.DistanceScale(model_->StepDistance());
  repulsor_radius_ = options_.repulsor_radius * unit;
  stop_threshold_ = options_.stop_threshold * unit;
  stop_descent_margin_ = options_.stop_descent_margin * unit;
  terms_ = MakePotentialTerms(*model_, goal_, buffer_, repulsor_radius_, options_);
}

void Navigator::ResetWithGoalEmbedding(const Embedding& goal) {
  for (float v : goal)
    if (!std::isfinite(v)) throw NumericalError("the goal embedding has NaN/Inf: the backbone is broken");
  goal_ = goal;
  reversed_goal_.clear();
  buffer_.clear();
  blocked_streak_ = 0;
  descent_steps_ = 0;
}

void Navigator::Reset(const Image& goal_front, const Image& goal_back) {
  ResetWithGoalEmbedding(model_->Embed(goal_front, goal_back));
  if (options_.stop_on_reversed_goal) reversed_goal_ = model_->Embed(goal_back, goal_front);
  for (float v : reversed_goal_)
    if (!std::isfinite(v))
      throw NumericalError("the reversed goal embedding has NaN/Inf: the backbone is broken");
}

void Navigator::Reset(const Observation& goal, const EpisodeContext&) { Reset(goal.front, goal.back); }

Decision Navigator::Act(const Observation& observation) {
  return Act(observation.front, observation.back, observation.scan);
}

Decision Navigator::Act(const Image& front, const Image& back, const LaserScan& scan) {
  return Decide(model_->Embed(front, back), collision_.ForwardBlocked(scan));
}

void Navigator::Remember(const Embedding& x) {
  if (options_.buffer_size == 0) return;
  buffer_.push_back(x);
  while (static_cast<int>(buffer_.size()) > options_.buffer_size) buffer_.pop_front();
}

double Navigator::GoalDistance(const float* x) const {
  return GoalDistance(x, LatentDistance(x, goal_.data(), model_->dim()));
}

double Navigator::GoalDistance(const float* x, double to_goal) const {
  if (reversed_goal_.empty()) return to_goal;
  return std::min(to_goal, LatentDistance(x, reversed_goal_.data(), model_->dim()));
}

CandidateBatch Navigator::Candidates(const Embedding& x, bool forward_blocked) const {
  CandidateBatch batch;
  batch.actions = {Action::kForward, Action::kRotateLeft, Action::kRotateRight};
  batch.collides = {forward_blocked, false, false};
  batch.dim = model_->dim();
  std::vector<std::int8_t> ids;
  for (auto a : batch.actions) ids.push_back(static_cast<std::int8_t>(a));
  model_->Forward(x, ids, &batch.next);
  for (float v : batch.next)
    if (!std::isfinite(v))
      throw NumericalError("f(x, a) has NaN/Inf: the forward kinematics model is broken");
  return batch;
}

Decision Navigator::Decide(const Embedding& x, bool forward_blocked) {
  O4A_CHECK(!goal_.empty(), "Navigator::Decide before Reset");
  const int dim = model_->dim();
  O4A_CHECK(static_cast<int>(x.size()) == dim, "embedding size");
  for (float v : x)
    if (!std::isfinite(v)) throw NumericalError("the current embedding has NaN/Inf: the backbone is broken");
  Decision d;
  d.goal_distance = LatentDistance(x.data(), goal_.data(), dim);
  const double here = GoalDistance(x.data(), d.goal_distance);
  bool stop = here < stop_threshold_;
  std::ostringstream why;
  if (d.goal_distance < stop_threshold_)
    why << "d_h to goal " << d.goal_distance << " < " << stop_threshold_;
  else if (stop)
    why << "d_h to the goal seen the other way round " << here << " < " << stop_threshold_;
  bool ik_stop = false;
  if (!stop && options_.stop_on_ik_connected) {
    const auto logits = model_->IkLogits(x, goal_);
    if (std::max_element(logits.begin(), logits.end()) != logits.begin()) {
      stop = ik_stop = true;
      why << "f† says the goal is connected";
    }
  }
  auto stop_here = [&] {
    d.action = Action::kStop;
    d.status = NavStatus::kReached;
    d.why = why.str();
    if (descent_steps_ > 0) d.why += ", after " + std::to_string(descent_steps_) + " step(s) down d_h";
    return d;
  };
  if (stop && (ik_stop || descent_steps_ >= options_.stop_descent_steps)) return stop_here();
  const CandidateBatch batch = Candidates(x, forward_blocked);
  if (stop) {
    // Within thresh: step on while a free waypoint is nearer the goal in d_h by the margin (the
    // threshold ball is entered at its rim); STOP where none is.
    std::size_t nearest = batch.actions.size();
    double nearest_distance = here - stop_descent_margin_;
    for (std::size_t k = 0; k < batch.actions.size(); ++k) {
      if (batch.collides[k]) continue;
      const double there = GoalDistance(batch.row(k));
      if (there < nearest_distance) nearest = k, nearest_distance = there;
    }
    if (nearest == batch.actions.size()) return stop_here();
    ++descent_steps_;
    d.action = batch.actions[nearest];
    why << ": " << ActionName(d.action) << " to d_h " << nearest_distance << " first";
    d.why = why.str();
    Remember(options_.buffer_predicted ? Embedding(batch.row(nearest), batch.row(nearest) + dim) : x);
    return d;
  }
  // Algorithm 1 keeps the current state in B while scoring (B starts as {x_0}).
  if (!options_.buffer_predicted) Remember(x);
  d.candidates = ScoreCandidates(terms_, batch);
  std::size_t best = batch.actions.size();
  for (std::size_t k = 0; k < batch.actions.size(); ++k)
    if (std::isfinite(d.candidates[k].total) &&
        (best == batch.actions.size() || d.candidates[k].total < d.candidates[best].total))
      best = k;
  // Walled in: FORWARD has been blocked for a full turn (or nothing is free at all). Keep
  // rotating, and say so.
  blocked_streak_ = forward_blocked ? blocked_streak_ + 1 : 0;
  if (best == batch.actions.size()) {
    d.action = Action::kRotateLeft;
    d.status = NavStatus::kBlocked;
    d.why = "no collision-free action: rotating";
    return d;
  }
  d.action = batch.actions[best];
  d.why = std::string(ActionName(d.action)) + ": potential " + std::to_string(d.candidates[best].total);
  if (blocked_streak_ >= options_.blocked_after) {
    d.status = NavStatus::kBlocked;
    d.why = "FORWARD blocked for " + std::to_string(blocked_streak_) + " decisions: rotating in place";
  }
  if (options_.buffer_predicted) Remember(Embedding(batch.row(best), batch.row(best) + dim));
  return d;
}

}  // namespace o4a::nav
