#pragma once
// f†'s loop closures checked against the recorded actions (o4a's addition, off in the paper's
// config; docs/LEARNING.md "Verifying loop closures"): the trajectories registered to one
// another through the closures themselves (registration.h) say where each closure's two frames
// are relative to one another; a closure the registration puts far apart joins two look-alike
// places — the classic consistency test of loop closures against odometry.
#include <cstdint>
#include <optional>
#include <vector>

#include "chains.h"
#include "dead_reckoning.h"
#include "o4a/core/connectivity_graph.h"

namespace o4a::learn {

struct OdometryCheck {
  double max_m = 0.5;  // closures registered further apart than this are dropped (> 0; the config's)
  double max_rad = 0.5235987755982988;  // … or turned further than this (30°)
  int registration_support = 20;        // closures that must agree to register two trajectories
  bool keep_unregistered = true;        // closures between trajectories that did not register
  bool cycle_check = false;             // RegistrationOptions::cycle_check
  bool join_pieces = false;             // RegistrationOptions::join_pieces
  bool refine_placement = false;        // RegistrationOptions::refine_placement
};

struct OdometryCheckResult {
  std::vector<GraphEdge> kept;
  std::vector<std::optional<Motion>> motion;  // per kept closure: its registered motion, if any
  std::int64_t inconsistent = 0;              // dropped: registered (or dead-reckoned) too far apart
  std::int64_t unregistered = 0;              // between trajectories that did not register (kept or dropped)
  std::int64_t registered_pairs = 0;
  std::int64_t cycle_inconsistent_pairs = 0;  // registrations dropped by the cycle check
  std::int64_t placed_trajectories = 0;       // placed by the refined placement (refine_placement)
};

// Closures within one trajectory are checked by dead reckoning, across two through the
// registration of their trajectories; closures of unregistered pairs are kept unchecked
// when check.keep_unregistered.
OdometryCheckResult KeepOdometryConsistentClosures(const std::vector<GraphEdge>& closures,
                                                   const Chains& chains, const StepSizes& steps,
                                                   const OdometryCheck& check);

}  // namespace o4a::learn
