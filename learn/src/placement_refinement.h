#pragma once
// Trajectories placed in one frame, refined by robust least squares over the rigid motions that
// relate them (a pose graph: registrations, and the dead reckoning that joins consecutive pieces),
// the standard back end of SLAM. The consensus of motion_consensus.h places each trajectory at the
// mode of where its neighbours put it, within a tolerance of about three actions; refined, the
// placement sits where all the agreeing motions pull together, and a registration shifted by a
// door's spacing (an outlier, under a Cauchy loss) hardly moves it.
#include <vector>

#include "dead_reckoning.h"

namespace o4a::learn {

struct RelativeMotion {
  int a = 0, b = 0;
  Motion b_in_a;       // b's anchor in a's anchor frame
  bool robust = true;  // a registration (may be an outlier); false: a join, trusted
};

struct PlacementRefinementOptions {
  double sigma_m = 0.3;                    // a motion's expected error, position …
  double sigma_rad = 0.17453292519943295;  // … and heading (10°)
  double loss_scale = 1.0;                 // Cauchy loss scale, in sigmas
  int max_iterations = 500;                // a realistic apartment's 2,400 pieces converge in about 220
};

// Refines the poses the motions touch (anchors in one frame); poses[fixed] stays put (the gauge).
void RefinePlacement(const std::vector<RelativeMotion>& motions, int fixed,
                     const PlacementRefinementOptions& options, std::vector<Motion>* poses);

}  // namespace o4a::learn
