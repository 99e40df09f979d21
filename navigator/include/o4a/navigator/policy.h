#pragma once
// The common shape of every navigation method (O4A and the baselines): reset on a goal
// image, then one decision per observation. Statuses are values (DESIGN.md convention 3).
#include <stdexcept>
#include <string>
#include <vector>

#include "o4a/core/environment.h"
#include "o4a/core/errors.h"
#include "o4a/core/observation.h"
#include "o4a/core/pose.h"

namespace o4a::nav {

// Raised when an embedding or a potential is NaN/Inf: a broken model, never a silent pick.
class NumericalError : public o4a::NumericalError {
 public:
  using o4a::NumericalError::NumericalError;
};

enum class NavStatus { kRunning = 0, kReached, kTimeout, kBlocked };
const char* NavStatusName(NavStatus s);

struct CandidateScore {
  Action action = Action::kForward;
  bool collides = false;
  double attractor = 0.0;  // p+(f(x, a), x_g)
  double repulsor = 0.0;   // Σ max(0, m_r − d_h(f(x, a), b))
  double total = 0.0;      // the weighted sum of the enabled terms (+inf when masked)
};

struct Decision {
  Action action = Action::kStop;
  NavStatus status = NavStatus::kRunning;  // kReached with STOP; kBlocked when no action was free
  double goal_distance = 0.0;              // d_h(x, x_g) (or the method's own distance)
  std::vector<CandidateScore> candidates;  // empty for methods without a potential
  std::string why;                         // one line for logs
};

// What an episode offers besides observations: the ground truth, for the oracle baselines
// only (the random agent's oracle stop, the shortest-path follower). O4A never reads it.
struct EpisodeContext {
  const Environment* env = nullptr;
  Pose2 goal;
};

class Policy {
 public:
  virtual ~Policy() = default;
  virtual std::string name() const = 0;
  virtual void Reset(const Observation& goal, const EpisodeContext& context) = 0;
  virtual Decision Act(const Observation& observation) = 0;
};

}  // namespace o4a::nav
