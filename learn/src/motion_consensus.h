#pragma once
// Consensus among noisy rigid motions (x, y, θ): the mode of a set of them, and the registrations
// of trajectories to one another that disagree with the placement most of them agree with.
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "dead_reckoning.h"
#include "placement_refinement.h"

namespace o4a::learn {

struct MotionTolerance {
  double position_m = 0.3;
  double heading_rad = 0.17453292519943295;  // 10°
};

// The motion that most others agree with (up to 256 tried), refined as the mean of those that
// agree with it; nullopt when fewer than min_support do.
std::optional<Motion> ModeOfMotions(const std::vector<Motion>& motions, const MotionTolerance& tolerance,
                                    int min_support);

// registrations: (A < B) -> B's first frame in A's. anchors[t]: a point of trajectory t in its own
// first frame (its frames' centroid), where registrations are compared, so that a small turn of a
// long trajectory does not count as a large shift of its first frame.
//
// Every trajectory of a connected set is placed in one frame: from a root, along the registrations,
// then each at the mode of where its registered neighbours put it, until none moves. Each root
// (up to 64 per set) gives a placement; the one the most registrations agree with is kept, and the
// registrations that disagree with it are returned. A stretch of look-alike places can register
// several trajectories wrongly and consistently with one another, so that each wrong pair has
// triangles that confirm it; the placement the true registrations make still outvotes them.
// `joins` (same form) place trajectories as registrations do but are never dropped nor counted
// in the vote: the dead reckoning that joins consecutive pieces of one recorded trajectory.
std::vector<std::pair<int, int>> RegistrationsAgainstConsensus(
    const std::map<std::pair<int, int>, Motion>& registrations, const std::vector<Motion>& anchors,
    const MotionTolerance& tolerance, const std::map<std::pair<int, int>, Motion>& joins = {});

struct PlacedAnchor {
  int set = -1;  // the connected set's first trajectory; -1: not placed (no registration nor join)
  Motion pose;   // the trajectory's anchor in that set's frame
};

// The same placement, then refined by robust least squares over every registration and join of
// the set (placement_refinement.h): where the true registrations pull together, so that two
// trajectories of one set can be related through it, registered or not.
std::vector<PlacedAnchor> RefinedPlacement(const std::map<std::pair<int, int>, Motion>& registrations,
                                           const std::vector<Motion>& anchors,
                                           const MotionTolerance& tolerance,
                                           const std::map<std::pair<int, int>, Motion>& joins,
                                           const PlacementRefinementOptions& least_squares);

}  // namespace o4a::learn
