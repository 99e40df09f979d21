#pragma once
// The trajectories of a dataset without its images: actions and boundaries only — no pose.
#include <cstdint>
#include <vector>

#include "o4a/core/dataset.h"

namespace o4a::learn {

// The trajectories of a dataset, frames numbered in file order across environments.
struct Chains {
  std::vector<std::int8_t> actions;                // per frame, kNoAction at trajectory ends
  std::vector<std::int32_t> trajectory;            // trajectory id per frame (global)
  std::vector<std::int32_t> traj_begin, traj_end;  // per trajectory id, [begin, end)
  std::vector<std::int32_t> env;                   // environment index per frame
  std::vector<std::int64_t> env_offsets;           // first frame per environment, plus N
  // Per trajectory id, the recorded trajectory it is a piece of (CutForDeadReckoning); empty: itself.
  std::vector<std::int32_t> recorded;
  // Per trajectory id, the action from its last frame to the next piece's first frame, which the cut
  // took out of `actions` (kNoAction: the recorded trajectory ends there); empty: not cut.
  std::vector<std::int8_t> cut_action;
  std::int64_t size() const { return static_cast<std::int64_t>(actions.size()); }
  // Every k-th recorded trajectory is held out for validation (k = 1 / fraction), the same ones
  // for every trainer; a piece is held out with its trajectory.
  bool HeldOut(std::int32_t traj, double validation_fraction) const;
};

Chains LoadChains(const DatasetReader& data);

// The trajectories cut into pieces of at most `span` actions (span + 1 frames), for the labels that
// integrate actions (revisits, registrations, the odometry check): where actions do not execute
// exactly, dead reckoning holds over a few steps only, so frames further apart are related through
// loop closures instead (docs/LEARNING.md, "Noisy actuation"). span <= 0: the trajectories as recorded.
Chains CutForDeadReckoning(const Chains& chains, int span);

}  // namespace o4a::learn
