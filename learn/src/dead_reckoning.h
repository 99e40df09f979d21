#pragma once
// Labels for f† from the recorded actions alone (no pose): the relative motion between two
// frames of one trajectory, integrated from the actions between them, and the IK class of
// that motion (NOT_CONNECTED unless it is exactly nothing, one step or one turn).
#include <cstdint>
#include <vector>

#include "o4a/core/dataset.h"

namespace o4a::learn {

struct StepSizes {
  double forward_m = 0.25;
  double rotate_rad = 0.2617993877991494;
};

// The action step sizes of a dataset; InputError when its environments differ.
StepSizes StepSizesOf(const DatasetReader& data);

// The pose of frame j in frame a's coordinates (x ahead, y left, theta counter-clockwise).
struct Motion {
  double x = 0, y = 0, theta = 0;
  Motion Inverse() const;  // the pose of frame a in frame j's coordinates
  // The pose of frame k in frame a's coordinates, `next` being k's pose in j's.
  Motion Then(const Motion& next) const;
};

// The exact motion of an IK class (1 STOP, 2 FORWARD, 3 LEFT, 4 RIGHT).
Motion MotionOfClass(int ik_class, const StepSizes& steps);

// Integrates actions[a .. j-1] (a <= j, the same trajectory).
Motion IntegrateActions(const std::vector<std::int8_t>& actions, std::int64_t a, std::int64_t j,
                        const StepSizes& steps);

// How far a motion may be from an action's exact motion and still count as that action.
struct LabelTolerance {
  double position_m = 1e-3;
  double heading_rad = 1e-3;
};

// 0 NOT_CONNECTED, 1 STOP, 2 FORWARD, 3 LEFT, 4 RIGHT (the IK classes): the action whose exact
// motion is nearest, if within the tolerance (the default: exact up to rounding).
int IkClassOf(const Motion& m, const StepSizes& steps, const LabelTolerance& tolerance = {});

}  // namespace o4a::learn
