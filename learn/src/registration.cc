#include "registration.h"

#include <algorithm>
#include <cmath>

#include "latent_neighbours.h"
#include "motion_consensus.h"
#include "o4a/core/pose.h"

namespace o4a::learn {

TrajectoryRegistration::TrajectoryRegistration(const Chains& chains, const StepSizes& steps,
                                               const std::vector<Closure>& closures,
                                               const RegistrationOptions& o)
    : chains_(chains), from_start_(static_cast<size_t>(chains.size())) {
  for (size_t t = 0; t < chains.traj_begin.size(); ++t)
    for (std::int64_t f = chains.traj_begin[t]; f + 1 < chains.traj_end[t]; ++f)
      from_start_[f + 1] = from_start_[f].Then(IntegrateActions(chains.actions, f, f + 1, steps));
  std::map<std::pair<int, int>, std::vector<Motion>> implied;
  for (const auto& c : closures) {
    const int a = chains.trajectory[c.from], b = chains.trajectory[c.to];
    if (a == b) continue;
    // P_to = P_from · M(class): B's start in A's frame is R_from · M · R_to⁻¹.
    const Motion start =
        from_start_[c.from].Then(MotionOfClass(c.ik_class, steps)).Then(from_start_[c.to].Inverse());
    if (a < b)
      implied[{a, b}].push_back(start);
    else
      implied[{b, a}].push_back(start.Inverse());
  }
  for (const auto& [pair, starts] : implied)
    if (const auto mode = ModeOfMotions(starts, {o.tolerance_m, o.tolerance_rad}, o.min_support))
      start_of_[pair] = *mode;
  if (!o.cycle_check) return;
  if (o.refine_placement)
    PlaceByRefinement(o, steps);
  else
    DropCycleInconsistentPairs(o, steps);
}

std::vector<Motion> TrajectoryRegistration::Centroids() const {
  std::vector<Motion> centroid(chains_.traj_begin.size());
  for (size_t t = 0; t < centroid.size(); ++t) {
    const std::int64_t begin = chains_.traj_begin[t], end = chains_.traj_end[t];
    for (std::int64_t f = begin; f < end; ++f) {
      centroid[t].x += from_start_[f].x / static_cast<double>(end - begin);
      centroid[t].y += from_start_[f].y / static_cast<double>(end - begin);
    }
  }
  return centroid;
}

std::map<std::pair<int, int>, Motion> TrajectoryRegistration::Joins(const RegistrationOptions& o,
                                                                    const StepSizes& steps) const {
  std::map<std::pair<int, int>, Motion> joins;  // (piece, next piece) -> the next one's first frame
  if (o.join_pieces)
    for (size_t t = 0; t + 1 < chains_.cut_action.size(); ++t)
      if (chains_.cut_action[t] != kNoAction) {
        const std::vector<std::int8_t> across{chains_.cut_action[t]};
        joins[{static_cast<int>(t), static_cast<int>(t + 1)}] =
            from_start_[chains_.traj_end[t] - 1].Then(IntegrateActions(across, 0, 1, steps));
      }
  return joins;
}

void TrajectoryRegistration::DropCycleInconsistentPairs(const RegistrationOptions& o,
                                                        const StepSizes& steps) {
  const auto dropped = RegistrationsAgainstConsensus(
      start_of_, Centroids(), {o.cycle_tolerance_m, o.cycle_tolerance_rad}, Joins(o, steps));
  for (const auto& pair : dropped) start_of_.erase(pair);
  cycle_inconsistent_ = static_cast<std::int64_t>(dropped.size());
}

void TrajectoryRegistration::PlaceByRefinement(const RegistrationOptions& o, const StepSizes& steps) {
  const std::vector<Motion> centroid = Centroids();
  const auto placed = RefinedPlacement(start_of_, centroid, {o.cycle_tolerance_m, o.cycle_tolerance_rad},
                                       Joins(o, steps), PlacementRefinementOptions{});
  placed_start_.assign(placed.size(), std::nullopt);
  placed_set_.assign(placed.size(), -1);
  for (size_t t = 0; t < placed.size(); ++t)
    if (placed[t].set >= 0) {
      placed_start_[t] = placed[t].pose.Then(centroid[t].Inverse());
      placed_set_[t] = placed[t].set;
      ++placed_trajectories_;
    }
}

std::optional<Motion> TrajectoryRegistration::Relative(std::int64_t i, std::int64_t j) const {
  const int a = chains_.trajectory[i], b = chains_.trajectory[j];
  if (a == b) return from_start_[i].Inverse().Then(from_start_[j]);
  if (!placed_set_.empty()) {
    if (placed_set_[a] < 0 || placed_set_[a] != placed_set_[b]) return std::nullopt;
    return from_start_[i]
        .Inverse()
        .Then(placed_start_[a]->Inverse())
        .Then(*placed_start_[b])
        .Then(from_start_[j]);
  }
  const auto found = start_of_.find({std::min(a, b), std::max(a, b)});
  if (found == start_of_.end()) return std::nullopt;
  const Motion b_in_a = a < b ? found->second : found->second.Inverse();
  return from_start_[i].Inverse().Then(b_in_a).Then(from_start_[j]);
}

RegisteredSearch MakeRegisteredSearch(double radius, double far_m, int min_support, bool cycle_check,
                                      bool join_pieces, bool refine_placement) {
  RegisteredSearch search;
  search.radius = radius;
  search.far_m = far_m;
  search.registration.min_support = min_support;
  search.registration.cycle_check = cycle_check;
  search.registration.join_pieces = join_pieces;
  search.registration.refine_placement = refine_placement;
  return search;
}

RegisteredPairs FindRegisteredPairs(const Chains& chains, const Embeddings& e, const StepSizes& steps,
                                    const RegisteredSearch& search, const PairClassifier& classify,
                                    const std::function<bool(std::int32_t)>& held_out) {
  // One direction of each pair is scored (half the cost; its closures register as well), and
  // a far pair is labelled both ways.
  std::vector<std::int64_t> from, to;
  for (size_t env = 0; env + 1 < chains.env_offsets.size(); ++env)
    ForEachPairWithin(e, chains.env_offsets[env], chains.env_offsets[env + 1], search.radius,
                      [&](std::int64_t i, std::int64_t j) {
                        if (j < i || chains.trajectory[i] == chains.trajectory[j]) return;
                        from.push_back(i);
                        to.push_back(j);
                      });
  const std::vector<int> classes = classify(from, to);
  std::vector<Closure> closures;
  for (size_t k = 0; k < from.size(); ++k)
    if (classes[k] != 0) closures.push_back({from[k], to[k], classes[k]});
  const TrajectoryRegistration registration(chains, steps, closures, search.registration);
  RegisteredPairs out;
  out.trajectory_pairs = registration.registered_pairs();
  out.cycle_inconsistent_pairs = registration.cycle_inconsistent_pairs();
  for (size_t k = 0; k < from.size(); ++k) {
    const auto m = registration.Relative(from[k], to[k]);
    if (!m) continue;
    const float d = static_cast<float>(std::hypot(m->x, m->y));
    const bool near = d <= search.far_m;
    if (near && !search.label_near) continue;
    const int forth = near ? IkClassOf(*m, steps, search.near_tolerance) : 0;
    const int back = near ? IkClassOf(m->Inverse(), steps, search.near_tolerance) : 0;
    if (!held_out(chains.trajectory[from[k]]) && !held_out(chains.trajectory[to[k]])) {
      out.train.Add(from[k], to[k], forth, d);
      out.train.Add(to[k], from[k], back, d);
    } else if (out.validation.size() < 4000) {
      out.validation.Add(from[k], to[k], forth, d);
      out.validation.Add(to[k], from[k], back, d);
    }
  }
  return out;
}

}  // namespace o4a::learn
