#pragma once
// The classes of the inverse kinematics head f† (the authors' labels): what connects a pair of
// views (x_i, x_j). A pair (x, x) is STOP, consecutive frames carry the recorded action, other
// pairs are NOT_CONNECTED. f†'s logits come in this order.
#include <algorithm>

#include "o4a/core/pose.h"

namespace o4a {

enum class IkClass : int { kNotConnected = 0, kStop = 1, kForward = 2, kLeft = 3, kRight = 4 };
constexpr int kNumIkClasses = 5;

constexpr int ToInt(IkClass c) { return static_cast<int>(c); }

// The class of a recorded action (an `Action`'s id: STOP 0 … ROTATE_RIGHT 3) is one above it.
constexpr int IkClassOfAction(int action_id) { return action_id + 1; }
// The action id a connected class stands for; -1 for NOT_CONNECTED.
constexpr int ActionOfIkClass(int ik_class) { return ik_class - 1; }

// The class of the largest of f†'s kNumIkClasses logits (the first on a tie).
inline int IkArgMax(const float* logits) {
  return static_cast<int>(std::max_element(logits, logits + kNumIkClasses) - logits);
}

static_assert(IkClassOfAction(static_cast<int>(Action::kRotateRight)) == ToInt(IkClass::kRight));
static_assert(kNumIkClasses == kNumActions + 1);

}  // namespace o4a
