#include "chains.h"

#include <algorithm>
#include <cmath>

namespace o4a::learn {

bool Chains::HeldOut(std::int32_t traj, double validation_fraction) const {
  const int n_traj = recorded.empty() ? static_cast<int>(traj_begin.size()) : recorded.back() + 1;
  if (validation_fraction <= 0 || n_traj < 2) return false;
  const int every = std::max(2, static_cast<int>(std::lround(1.0 / validation_fraction)));
  const std::int32_t t = recorded.empty() ? traj : recorded[static_cast<size_t>(traj)];
  return t % every == every - 1;
}

Chains CutForDeadReckoning(const Chains& c, int span) {
  if (span <= 0) return c;
  Chains out;
  out.actions = c.actions;
  out.env = c.env;
  out.env_offsets = c.env_offsets;
  out.trajectory.resize(c.trajectory.size());
  for (size_t t = 0; t < c.traj_begin.size(); ++t) {
    const std::int32_t recorded = c.recorded.empty() ? static_cast<std::int32_t>(t) : c.recorded[t];
    for (std::int32_t begin = c.traj_begin[t]; begin < c.traj_end[t]; begin += span + 1) {
      const std::int32_t end = std::min(c.traj_end[t], begin + span + 1);
      const auto id = static_cast<std::int32_t>(out.traj_begin.size());
      out.traj_begin.push_back(begin);
      out.traj_end.push_back(end);
      out.recorded.push_back(recorded);
      const bool cut_before = end == c.traj_end[t] && !c.cut_action.empty();  // c was cut already
      out.cut_action.push_back(cut_before ? c.cut_action[t] : c.actions[end - 1]);
      for (std::int32_t f = begin; f < end; ++f) out.trajectory[f] = id;
      out.actions[end - 1] = kNoAction;  // the step to the next piece is not integrated
    }
  }
  return out;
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
