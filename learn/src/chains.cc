#include "chains.h"

#include <algorithm>
#include <cmath>

namespace o4a::learn {

bool Chains::HeldOut(std::int32_t traj, double validation_fraction) const {
  const int n_traj = static_cast<int>(traj_begin.size());
  if (validation_fraction <= 0 || n_traj < 2) return false;
  const int every = std::max(2, static_cast<int>(std::lround(1.0 / validation_fraction)));
  return traj % every == every - 1;
}

Chains LoadChains(const DatasetReader& data) {
  Chains s;
  std::int64_t offset = 0;
  std::int32_t traj_id = 0;
  for (int e = 0; e < static_cast<int>(data.environments().size()); ++e) {
    s.env_offsets.push_back(offset);
    const std::int64_t count = data.NumFrames(e);
    const auto actions = data.Actions(e);
    s.actions.insert(s.actions.end(), actions.begin(), actions.end());
    for (const auto& span : data.Trajectories(e)) {
      s.traj_begin.push_back(static_cast<std::int32_t>(offset + span.begin));
      s.traj_end.push_back(static_cast<std::int32_t>(offset + span.begin + span.length));
      for (std::int64_t t = 0; t < span.length; ++t) s.trajectory.push_back(traj_id);
      ++traj_id;
    }
    for (std::int64_t t = 0; t < count; ++t) s.env.push_back(e);
    offset += count;
  }
  s.env_offsets.push_back(offset);
  return s;
}

}  // namespace o4a::learn
