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
  std::int64_t size() const { return static_cast<std::int64_t>(actions.size()); }
  // Every k-th trajectory is held out for validation (k = 1 / fraction), the same ones
  // for every trainer.
  bool HeldOut(std::int32_t traj, double validation_fraction) const;
};

Chains LoadChains(const DatasetReader& data);

}  // namespace o4a::learn
