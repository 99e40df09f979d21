#include "registration.h"

#include <algorithm>
#include <cmath>

#include "latent_neighbours.h"
#include "o4a/core/pose.h"

namespace o4a::learn {

namespace {

bool Agree(const Motion& a, const Motion& b, const RegistrationOptions& o) {
  return std::hypot(a.x - b.x, a.y - b.y) < o.tolerance_m && std::abs(WrapAngle(a.theta - b.theta)) < o.tolerance_rad;
}

// The implied start that most others agree with (up to 256 tried), refined as the mean of
// those that agree with it; nullopt when fewer than min_support do.
std::optional<Motion> Mode(const std::vector<Motion>& starts, const RegistrationOptions& o) {
  if (static_cast<int>(starts.size()) < o.min_support) return std::nullopt;
  const size_t stride = std::max<size_t>(1, starts.size() / 256);
  size_t best = 0;
  int best_support = -1;
  for (size_t c = 0; c < starts.size(); c += stride) {
    int support = 0;
    for (const auto& s : starts) support += Agree(starts[c], s, o);
    if (support > best_support) {
      best_support = support;
      best = c;
    }
  }
  if (best_support < o.min_support) return std::nullopt;
  double x = 0, y = 0, cs = 0, sn = 0;
  for (const auto& s : starts)
    if (Agree(starts[best], s, o)) {
      x += s.x;
      y += s.y;
      cs += std::cos(s.theta);
      sn += std::sin(s.theta);
    }
  return Motion{x / best_support, y / best_support, std::atan2(sn, cs)};
}

}  // namespace

TrajectoryRegistration::TrajectoryRegistration(const Chains& chains, const StepSizes& steps,
                                               const std::vector<Closure>& closures, const RegistrationOptions& o)
    : chains_(chains), from_start_(static_cast<size_t>(chains.size())) {
  for (size_t t = 0; t < chains.traj_begin.size(); ++t)
    for (std::int64_t f = chains.traj_begin[t]; f + 1 < chains.traj_end[t]; ++f)
      from_start_[f + 1] = from_start_[f].Then(IntegrateActions(chains.actions, f, f + 1, steps));
  std::map<std::pair<int, int>, std::vector<Motion>> implied;
  for (const auto& c : closures) {
    const int a = chains.trajectory[c.from], b = chains.trajectory[c.to];
    if (a == b) continue;
    // P_to = P_from · M(class): B's start in A's frame is R_from · M · R_to⁻¹.
    const Motion start = from_start_[c.from].Then(MotionOfClass(c.ik_class, steps)).Then(from_start_[c.to].Inverse());
    if (a < b)
      implied[{a, b}].push_back(start);
    else
      implied[{b, a}].push_back(start.Inverse());
  }
  for (const auto& [pair, starts] : implied)
    if (const auto mode = Mode(starts, o)) start_of_[pair] = *mode;
  if (o.cycle_check) DropCycleInconsistentPairs(o);
}

void TrajectoryRegistration::DropCycleInconsistentPairs(const RegistrationOptions& o) {
  // start[A][B]: B's first frame in A's, both ways round.
  std::map<int, std::map<int, Motion>> start;
  for (const auto& [pair, m] : start_of_) {
    start[pair.first][pair.second] = m;
    start[pair.second][pair.first] = m.Inverse();
  }
  std::vector<std::pair<int, int>> dropped;
  for (const auto& [pair, direct] : start_of_) {
    const auto& [a, b] = pair;
    int agree = 0, disagree = 0;
    for (const auto& [c, a_to_c] : start[a]) {
      const auto c_to_b = start[c].find(b);
      if (c == b || c_to_b == start[c].end()) continue;
      const Motion off = direct.Inverse().Then(a_to_c.Then(c_to_b->second));  // identity when consistent
      const bool same = std::hypot(off.x, off.y) < o.cycle_tolerance_m &&
                        std::abs(WrapAngle(off.theta)) < o.cycle_tolerance_rad;
      (same ? agree : disagree) += 1;
    }
    if (disagree > agree) dropped.push_back(pair);
  }
  // All judged on the same registrations first, then dropped: the order of the pairs does not matter.
  for (const auto& pair : dropped) start_of_.erase(pair);
  cycle_inconsistent_ = static_cast<std::int64_t>(dropped.size());
}

std::optional<Motion> TrajectoryRegistration::Relative(std::int64_t i, std::int64_t j) const {
  const int a = chains_.trajectory[i], b = chains_.trajectory[j];
  if (a == b) return from_start_[i].Inverse().Then(from_start_[j]);
  const auto found = start_of_.find({std::min(a, b), std::max(a, b)});
  if (found == start_of_.end()) return std::nullopt;
  const Motion b_in_a = a < b ? found->second : found->second.Inverse();
  return from_start_[i].Inverse().Then(b_in_a).Then(from_start_[j]);
}

RegisteredSearch MakeRegisteredSearch(double radius, double far_m, int min_support, bool cycle_check) {
  RegisteredSearch search{radius, far_m, {}};
  search.registration.min_support = min_support;
  search.registration.cycle_check = cycle_check;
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
    if (d <= search.far_m) continue;
    if (!held_out(chains.trajectory[from[k]]) && !held_out(chains.trajectory[to[k]])) {
      out.train.Add(from[k], to[k], 0, d);
      out.train.Add(to[k], from[k], 0, d);
    } else if (out.validation.size() < 4000) {
      out.validation.Add(from[k], to[k], 0, d);
      out.validation.Add(to[k], from[k], 0, d);
    }
  }
  return out;
}

}  // namespace o4a::learn
