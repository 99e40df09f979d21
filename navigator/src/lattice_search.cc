#include "o4a/navigator/lattice_search.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <queue>
#include <unordered_map>

namespace o4a::nav {
namespace {

struct Node {
  Pose2 pose;
  int heading = 0;  // turns from the start heading, mod the turns in a circle
  double cost = 0;  // metres walked plus the turns' cost
  int parent = -1;
  Action action = Action::kStop;  // the motion from the parent
};

// Poses closer than 2 cm with the same heading are one state: the lattice's steps, taken in
// different orders, land a rounding error apart.
std::uint64_t Key(const Pose2& p, int heading) {
  constexpr double kCell = 0.02;
  const auto cx = static_cast<std::uint64_t>(static_cast<std::int64_t>(std::lround(p.x / kCell)) & 0xFFFFFF);
  const auto cy = static_cast<std::uint64_t>(static_cast<std::int64_t>(std::lround(p.y / kCell)) & 0xFFFFFF);
  return (cx << 40) | (cy << 16) | static_cast<std::uint64_t>(heading);
}

}  // namespace

std::optional<bool> ForwardFreeAt(const Environment& env, const CollisionChecker& collision,
                                  const Pose2& pose) {
  PoseProbe probe;
  if (!env.ProbeAt(pose, collision.Reach(), &probe)) return std::nullopt;
  return !probe.forward_collides && !collision.ForwardBlocked(probe.scan);
}

LatticePath SearchLatticePath(const Environment& env, const CollisionChecker& collision, const Pose2& start,
                              const Point2& target, double reach_m, const LatticeSearchOptions& options) {
  LatticePath out;
  if (!ForwardFreeAt(env, collision, start)) return out;  // the environment cannot probe
  const double turn = DegToRad(options.rotate_step_deg);
  const int turns = static_cast<int>(std::lround(2 * kPi / turn));
  // Admissible: the geodesic never exceeds a path the box lets through.
  const auto heuristic = [&](const Pose2& p) {
    return std::max(0.0, env.GeodesicDistance(p.position(), target) - reach_m);
  };

  std::vector<Node> nodes{{start, 0, 0.0, -1, Action::kStop}};
  std::unordered_map<std::uint64_t, int> best{{Key(start, 0), 0}};
  using Entry = std::pair<double, int>;  // f = cost + heuristic, node
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  open.push({heuristic(start), 0});
  std::vector<bool> closed(1, false);
  while (!open.empty() && out.expanded < options.max_states) {
    const int i = open.top().second;
    open.pop();
    if (closed[i]) continue;
    closed[i] = true;
    ++out.expanded;
    const Node n = nodes[i];
    if (env.GeodesicDistance(n.pose.position(), target) <= reach_m) {
      for (int k = i; nodes[k].parent >= 0; k = nodes[k].parent) out.actions.push_back(nodes[k].action);
      std::reverse(out.actions.begin(), out.actions.end());
      return out;
    }
    const auto relax = [&](const Pose2& pose, int heading, double cost, Action action) {
      const int h = (heading + turns) % turns;
      const std::uint64_t key = Key(pose, h);
      const auto it = best.find(key);
      if (it != best.end() && nodes[it->second].cost <= cost) return;
      const double to_go = heuristic(pose);
      if (!std::isfinite(to_go)) return;  // off the navigable space
      nodes.push_back({pose, h, cost, i, action});
      closed.push_back(false);
      best[key] = static_cast<int>(nodes.size()) - 1;
      open.push({cost + to_go, static_cast<int>(nodes.size()) - 1});
    };
    if (ForwardFreeAt(env, collision, n.pose).value_or(false)) {
      const Pose2 p{n.pose.x + options.forward_step_m * std::cos(n.pose.theta),
                    n.pose.y + options.forward_step_m * std::sin(n.pose.theta), n.pose.theta};
      relax(p, n.heading, n.cost + options.forward_step_m, Action::kForward);
    }
    relax({n.pose.x, n.pose.y, WrapAngle(n.pose.theta + turn)}, n.heading + 1, n.cost + options.turn_cost_m,
          Action::kRotateLeft);
    relax({n.pose.x, n.pose.y, WrapAngle(n.pose.theta - turn)}, n.heading - 1, n.cost + options.turn_cost_m,
          Action::kRotateRight);
  }
  return out;
}

}  // namespace o4a::nav
