#pragma once
// One picture of a decision for rviz / rqt_image_view: the current views (top row), the
// goal's views (bottom row) and a bar per candidate action on the right, its height the
// candidate's potential relative to the largest finite one; the chosen action's bar is
// green, the others grey, masked (colliding) candidates a full red bar.
#include <cstddef>  // before observation.h, which uses size_t without it

#include "o4a/core/observation.h"
#include "o4a/navigator/policy.h"

namespace o4a::ros1 {

// `tile`: the side in pixels each view is scaled to (nearest neighbour).
Image RenderDecision(const Image& front, const Image& back, const Image& goal_front, const Image& goal_back,
                     const nav::Decision& decision, int tile = 96);

}  // namespace o4a::ros1
