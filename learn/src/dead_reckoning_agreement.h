#pragma once
// How far dead reckoning holds, from the data itself (no pose, no noise model): f†'s closures
// between two frames of one trajectory say which action (STOP, FORWARD, a turn) separates them;
// dead reckoning over the actions between them says the same when the actions executed as
// recorded. The share of closures on which the two agree, by the number of actions between the
// frames, stays level in an exact world (its level is f†'s precision on revisits) and falls with
// the span where wheels slip and turns over- or undershoot.
#include <cstdint>
#include <string>
#include <vector>

#include "chains.h"
#include "dead_reckoning.h"
#include "motion_consensus.h"

namespace o4a::learn {

struct SpanBin {
  int min_actions = 0, max_actions = 0;  // (min, max]
  std::int64_t closures = 0, agreeing = 0;
  double share() const {
    return closures > 0 ? static_cast<double>(agreeing) / static_cast<double>(closures) : 0.0;
  }
};

struct DeadReckoningAgreement {
  std::vector<SpanBin> bins;  // 8-16, 16-32, … actions
  // The longest span over which the share stays at least half that of the shortest bin (bins of
  // fewer than 50 closures do not count); 0 when it stays so over every span seen.
  int holding_span = 0;
  std::string BriefReport() const;
};

// closures: pairs (from, to) of one trajectory more than 8 actions apart with f†'s class (1..4;
// 0, NOT_CONNECTED, is skipped). They agree when dead reckoning puts `to` within `tolerance` of
// where the class's exact motion puts it.
DeadReckoningAgreement MeasureDeadReckoningAgreement(const Chains& chains, const StepSizes& steps,
                                                     const std::vector<std::int64_t>& from,
                                                     const std::vector<std::int64_t>& to,
                                                     const std::vector<int>& ik_class,
                                                     const MotionTolerance& tolerance = {});

}  // namespace o4a::learn
