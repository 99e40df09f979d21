#pragma once
// The potential of Eq. 5 as a list of weighted terms (nav2-critic style, DESIGN.md
// convention 5): the geodesic attractor p+, the repulsors p− around the buffer of past
// states, and the collision mask. Ablations switch terms off in the config.
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "o4a/core/pose.h"
#include "o4a/navigator/latent_model.h"
#include "o4a/navigator/policy.h"

namespace o4a::nav {

// The candidate waypoints of one decision: f(x, a) per action, row after row.
struct CandidateBatch {
  std::vector<Action> actions;
  std::vector<bool> collides;
  std::vector<float> next;  // actions.size() × dim
  int dim = 0;
  const float* row(std::size_t k) const { return next.data() + k * dim; }
};

class PotentialTerm {
 public:
  PotentialTerm(std::string name, double weight, bool enabled)
      : name_(std::move(name)), weight_(weight), enabled_(enabled) {}
  virtual ~PotentialTerm() = default;
  const std::string& name() const { return name_; }
  double weight() const { return weight_; }
  bool enabled() const { return enabled_; }
  // One raw (unweighted) score per candidate.
  virtual void Score(const CandidateBatch& batch, std::vector<double>* scores) const = 0;

 private:
  std::string name_;
  double weight_;
  bool enabled_;
};

// p+(f(x, a), x_g): the learned geodesic distance to the goal.
class AttractorTerm : public PotentialTerm {
 public:
  AttractorTerm(const LatentModel& model, const Embedding& goal, double weight, bool enabled)
      : PotentialTerm("attractor", weight, enabled), model_(model), goal_(goal) {}
  void Score(const CandidateBatch& batch, std::vector<double>* scores) const override;

 private:
  const LatentModel& model_;
  const Embedding& goal_;
};

// Σ_b max(0, m_r − ‖f(x, a) − b‖) over the buffer of visited (or predicted) embeddings.
class RepulsorTerm : public PotentialTerm {
 public:
  RepulsorTerm(const std::deque<Embedding>& buffer, double radius, double weight, bool enabled)
      : PotentialTerm("repulsor", weight, enabled), buffer_(buffer), radius_(radius) {}
  void Score(const CandidateBatch& batch, std::vector<double>* scores) const override;

 private:
  const std::deque<Embedding>& buffer_;
  double radius_;
};

// +inf for an action the laser says would collide (only FORWARD can).
class CollisionMaskTerm : public PotentialTerm {
 public:
  explicit CollisionMaskTerm(bool enabled) : PotentialTerm("collision_mask", 1.0, enabled) {}
  void Score(const CandidateBatch& batch, std::vector<double>* scores) const override;
};

// Every candidate of `batch` scored by the enabled terms: the raw attractor and repulsor, and
// the weighted sum (+inf where masked). NumericalError when a term is NaN, or infinite other
// than the mask.
std::vector<CandidateScore> ScoreCandidates(const std::vector<std::unique_ptr<PotentialTerm>>& terms,
                                            const CandidateBatch& batch);

double LatentDistance(const float* a, const float* b, int dim);

}  // namespace o4a::nav
