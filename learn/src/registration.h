#pragma once
// Trajectories placed relative to one another through f†'s loop closures, from the actions
// alone (no pose). Dead reckoning gives every frame's pose in its trajectory's first frame, so
// a closure (i, j) with f†'s action between trajectories A and B implies where B started in
// A's frame. True closures agree on it; look-alike places scatter. The mode of the implied
// starts, when enough closures support it, registers the pair — the classic consistency test
// of loop closures against odometry — and dead reckoning then tells how far apart any frame of
// A is from any frame of B: the cross-trajectory labels f† cannot get from one trajectory.
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "chains.h"
#include "dead_reckoning.h"
#include "revisits.h"

namespace o4a::learn {

struct Closure {
  std::int64_t from = 0, to = 0;
  int ik_class = 1;  // f†'s class for (from, to): 1 STOP, 2 FORWARD, 3 LEFT, 4 RIGHT
};

struct RegistrationOptions {
  int min_support = 20;      // closures that must agree on a pair's transform
  double tolerance_m = 0.3;  // "agree": implied starts within about one action of each other
  double tolerance_rad = 0.17453292519943295;  // 10°
  // Cycle consistency: the pairs that disagree, by more than these, with the placement of all
  // the trajectories that most registrations agree with (motion_consensus.h) are dropped. It
  // removes the registrations a stretch of look-alike places supports on its own (a corridor
  // shifted by a door's spacing, a ring corridor turned half round).
  bool cycle_check = false;
  // With pieces (CutForDeadReckoning), the cycle check also places each piece after the one before
  // it by dead reckoning across the cut: one recorded trajectory's pieces stay in line.
  bool join_pieces = false;
  // With cycle_check: the cycle check's placement refined by robust least squares instead
  // (motion_consensus.h), nothing dropped, and any two trajectories of one placed set related
  // through it, registered or not: the placement is the map the registrations agree on.
  bool refine_placement = false;
  double cycle_tolerance_m = 1.0;
  double cycle_tolerance_rad = 0.2617993877991494;  // 15°
};

class TrajectoryRegistration {
 public:
  // Closures within one trajectory are ignored (dead reckoning already relates its frames).
  TrajectoryRegistration(const Chains& chains, const StepSizes& steps, const std::vector<Closure>& closures,
                         const RegistrationOptions& options);

  // The pose of frame j in frame i's coordinates: by dead reckoning on one trajectory, through
  // the registration across two (through the refined placement, with refine_placement); nullopt
  // when their trajectories are not registered (not placed in one set).
  std::optional<Motion> Relative(std::int64_t i, std::int64_t j) const;

  std::int64_t registered_pairs() const { return static_cast<std::int64_t>(start_of_.size()); }
  std::int64_t cycle_inconsistent_pairs() const { return cycle_inconsistent_; }
  std::int64_t placed_trajectories() const { return placed_trajectories_; }

 private:
  const Chains& chains_;
  std::vector<Motion> from_start_;                  // each frame's pose in its trajectory's first frame
  std::map<std::pair<int, int>, Motion> start_of_;  // (A < B) -> B's first frame in A's first frame
  std::int64_t cycle_inconsistent_ = 0;
  // With refine_placement: each trajectory's first frame in the frame of its placed set, and that set.
  std::vector<std::optional<Motion>> placed_start_;
  std::vector<int> placed_set_;
  std::int64_t placed_trajectories_ = 0;
  std::vector<Motion> Centroids() const;  // each trajectory's frames' centroid, in its first frame
  std::map<std::pair<int, int>, Motion> Joins(const RegistrationOptions& options,
                                              const StepSizes& steps) const;
  void DropCycleInconsistentPairs(const RegistrationOptions& options, const StepSizes& steps);
  void PlaceByRefinement(const RegistrationOptions& options, const StepSizes& steps);
};

// f†'s classes (0 NOT_CONNECTED … 4 RIGHT) for the pairs (from[k], to[k]).
using PairClassifier = std::function<std::vector<int>(const std::vector<std::int64_t>& from,
                                                      const std::vector<std::int64_t>& to)>;

struct RegisteredSearch {
  double radius = 3.25;              // candidate pairs within this d_h
  double far_m = 0.75;               // registered further apart than this: NOT_CONNECTED
  RegistrationOptions registration;  // how the trajectories are registered
  // Also the pairs registered within far_m, labelled with the class of their registered motion
  // as a trajectory's revisits are with their dead-reckoned one (NOT_CONNECTED when none fits).
  bool label_near = false;
  LabelTolerance near_tolerance;
};

// The search of train_ik's and train_local's keys: the registration's tolerances are its defaults.
RegisteredSearch MakeRegisteredSearch(double radius, double far_m, int min_support, bool cycle_check,
                                      bool join_pieces, bool refine_placement);

struct RegisteredPairs {
  LabelledPairs train;                        // pairs of two kept trajectories
  LabelledPairs validation;                   // pairs with a held-out trajectory (at most 4,000)
  std::int64_t trajectory_pairs = 0;          // pairs of trajectories registered
  std::int64_t cycle_inconsistent_pairs = 0;  // registrations the cycle check dropped
};

// Every pair of two trajectories within the radius is classified; the closures among them
// register the trajectories; the pairs the registration puts more than far_m apart are
// returned as NOT_CONNECTED, with their distance (and the nearer ones, with label_near).
RegisteredPairs FindRegisteredPairs(const Chains& chains, const Embeddings& e, const StepSizes& steps,
                                    const RegisteredSearch& search, const PairClassifier& classify,
                                    const std::function<bool(std::int32_t)>& held_out);

}  // namespace o4a::learn
