#include "motion_consensus.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "o4a/core/pose.h"

namespace o4a::learn {

namespace {

bool Agree(const Motion& a, const Motion& b, const MotionTolerance& t) {
  return std::hypot(a.x - b.x, a.y - b.y) < t.position_m &&
         std::abs(WrapAngle(a.theta - b.theta)) < t.heading_rad;
}

struct Link {
  int other = 0;
  Motion other_here;  // the other's anchor in this trajectory's anchor frame
  bool join = false;  // dead reckoning across a cut, not a registration: never voted on
};

class Placement {
 public:
  Placement(const std::vector<std::vector<Link>>& links, const std::vector<int>& members,
            const MotionTolerance& t)
      : links_(links), members_(members), tolerance_(t), pose_(links.size()) {}

  // Breadth-first from the root along the registrations, then every member at the mode of where
  // its neighbours put it (at most 20 rounds, fewer when none moves).
  void From(int root) {
    std::fill(pose_.begin(), pose_.end(), std::nullopt);
    pose_[root] = Motion{};
    std::vector<int> order{root};
    for (size_t k = 0; k < order.size(); ++k)
      for (const Link& l : links_[order[k]])
        if (!pose_[l.other]) {
          pose_[l.other] = pose_[order[k]]->Then(l.other_here);
          order.push_back(l.other);
        }
    std::vector<Motion> candidates;
    for (int round = 0; round < 20; ++round) {
      bool moved = false;
      for (int t : order) {
        if (t == root) continue;
        candidates.clear();
        for (const Link& l : links_[t]) candidates.push_back(pose_[l.other]->Then(l.other_here.Inverse()));
        const Motion mode = *ModeOfMotions(candidates, tolerance_, 1);
        moved |= !Agree(mode, *pose_[t], tolerance_);
        pose_[t] = mode;
      }
      if (!moved) break;
    }
  }

  // Every member placed (the others at the origin).
  std::vector<Motion> Poses() const {
    std::vector<Motion> out(pose_.size());
    for (int t : members_) out[t] = *pose_[t];
    return out;
  }

  bool Agrees(int a, const Link& l) const {
    return Agree(pose_[a]->Inverse().Then(*pose_[l.other]), l.other_here, tolerance_);
  }

  int Agreeing() const {
    int n = 0;
    for (int a : members_)
      for (const Link& l : links_[a]) n += !l.join && a < l.other && Agrees(a, l);
    return n;
  }

 private:
  const std::vector<std::vector<Link>>& links_;
  const std::vector<int>& members_;
  MotionTolerance tolerance_;
  std::vector<std::optional<Motion>> pose_;
};

}  // namespace

std::optional<Motion> ModeOfMotions(const std::vector<Motion>& motions, const MotionTolerance& t,
                                    int min_support) {
  if (motions.empty() || static_cast<int>(motions.size()) < min_support) return std::nullopt;
  const size_t stride = std::max<size_t>(1, motions.size() / 256);
  size_t best = 0;
  int best_support = -1;
  for (size_t c = 0; c < motions.size(); c += stride) {
    int support = 0;
    for (const auto& m : motions) support += Agree(motions[c], m, t);
    if (support > best_support) {
      best_support = support;
      best = c;
    }
  }
  if (best_support < min_support) return std::nullopt;
  double x = 0, y = 0, cs = 0, sn = 0;
  for (const auto& m : motions)
    if (Agree(motions[best], m, t)) {
      x += m.x;
      y += m.y;
      cs += std::cos(m.theta);
      sn += std::sin(m.theta);
    }
  return Motion{x / best_support, y / best_support, std::atan2(sn, cs)};
}

namespace {

// Links both ways between the trajectories' anchors: registrations, then joins.
std::vector<std::vector<Link>> LinksOf(const std::map<std::pair<int, int>, Motion>& registrations,
                                       const std::vector<Motion>& anchors,
                                       const std::map<std::pair<int, int>, Motion>& joins) {
  std::vector<std::vector<Link>> links(anchors.size());
  const auto add = [&](const std::map<std::pair<int, int>, Motion>& starts, bool join) {
    for (const auto& [pair, start] : starts) {
      const auto [a, b] = pair;
      const Motion b_in_a = anchors[a].Inverse().Then(start).Then(anchors[b]);
      links[a].push_back({b, b_in_a, join});
      links[b].push_back({a, b_in_a.Inverse(), join});
    }
  };
  add(registrations, false);
  add(joins, true);
  return links;
}

// Calls placed(members, placement, root) with each connected set's best placement.
template <typename Placed>
void ForEachConsensusPlacement(const std::vector<std::vector<Link>>& links, const MotionTolerance& tolerance,
                               Placed&& placed) {
  const int n = static_cast<int>(links.size());
  std::vector<bool> seen(static_cast<size_t>(n), false);
  for (int first = 0; first < n; ++first) {
    if (seen[first] || links[first].empty()) continue;
    std::vector<int> members{first};
    seen[first] = true;
    for (size_t k = 0; k < members.size(); ++k)
      for (const Link& l : links[members[k]])
        if (!seen[l.other]) {
          seen[l.other] = true;
          members.push_back(l.other);
        }
    std::sort(members.begin(), members.end());
    Placement placement(links, members, tolerance);
    int best_root = members[0], best_agreeing = -1;
    const size_t stride = std::max<size_t>(1, members.size() / 64);
    for (size_t k = 0; k < members.size(); k += stride) {
      placement.From(members[k]);
      if (const int agreeing = placement.Agreeing(); agreeing > best_agreeing) {
        best_agreeing = agreeing;
        best_root = members[k];
      }
    }
    placement.From(best_root);
    placed(members, placement, best_root);
  }
}

}  // namespace

std::vector<std::pair<int, int>> RegistrationsAgainstConsensus(
    const std::map<std::pair<int, int>, Motion>& registrations, const std::vector<Motion>& anchors,
    const MotionTolerance& tolerance, const std::map<std::pair<int, int>, Motion>& joins) {
  const auto links = LinksOf(registrations, anchors, joins);
  std::vector<std::pair<int, int>> against;
  ForEachConsensusPlacement(links, tolerance,
                            [&](const std::vector<int>& members, const Placement& placement, int) {
                              for (int a : members)
                                for (const Link& l : links[a])
                                  if (!l.join && a < l.other && !placement.Agrees(a, l))
                                    against.emplace_back(a, l.other);
                            });
  return against;
}

std::vector<PlacedAnchor> RefinedPlacement(const std::map<std::pair<int, int>, Motion>& registrations,
                                           const std::vector<Motion>& anchors,
                                           const MotionTolerance& tolerance,
                                           const std::map<std::pair<int, int>, Motion>& joins,
                                           const PlacementRefinementOptions& least_squares) {
  const auto links = LinksOf(registrations, anchors, joins);
  std::vector<PlacedAnchor> out(anchors.size());
  ForEachConsensusPlacement(links, tolerance,
                            [&](const std::vector<int>& members, const Placement& placement, int root) {
                              std::vector<RelativeMotion> motions;
                              for (int a : members)
                                for (const Link& l : links[a])
                                  if (a < l.other) motions.push_back({a, l.other, l.other_here, !l.join});
                              std::vector<Motion> poses = placement.Poses();
                              RefinePlacement(motions, root, least_squares, &poses);
                              for (int t : members) out[t] = {members[0], poses[t]};
                            });
  return out;
}

}  // namespace o4a::learn
