#include "closure_verification.h"

#include <cmath>

#include "o4a/core/pose.h"
#include "registration.h"

namespace o4a::learn {

OdometryCheckResult KeepOdometryConsistentClosures(const std::vector<GraphEdge>& closures,
                                                   const Chains& chains, const StepSizes& steps,
                                                   const OdometryCheck& check) {
  OdometryCheckResult out;
  std::vector<Closure> as_classes;
  as_classes.reserve(closures.size());
  for (const auto& c : closures) as_classes.push_back({c.source, c.target, c.action + 1});
  RegistrationOptions options;
  options.min_support = check.registration_support;
  options.cycle_check = check.cycle_check;
  options.join_pieces = check.join_pieces;
  options.refine_placement = check.refine_placement;
  const TrajectoryRegistration registration(chains, steps, as_classes, options);
  out.registered_pairs = registration.registered_pairs();
  out.cycle_inconsistent_pairs = registration.cycle_inconsistent_pairs();
  out.placed_trajectories = registration.placed_trajectories();
  for (const auto& c : closures) {
    const auto m = registration.Relative(c.source, c.target);
    if (!m) ++out.unregistered;
    const bool keep =
        m ? std::hypot(m->x, m->y) <= check.max_m && std::abs(WrapAngle(m->theta)) <= check.max_rad
          : check.keep_unregistered;
    if (m && !keep) ++out.inconsistent;
    if (keep) {
      out.kept.push_back(c);
      out.motion.push_back(m);
    }
  }
  return out;
}

}  // namespace o4a::learn
