#!/usr/bin/python3
"""What O4A's stop rule could tell, read off an episode log (`o4a navigate eval` without --no-trace):
d_h to the goal by distance to it, how well d_h (and p+, the least attractor of a step's candidates)
tell a step within 1 m of the goal from one 1-2.5 m away, what extra STOP rules would have given,
whether the attractor could veto the STOPs made far from the goal (look-alikes of the goal view), and
how the STOPs 1-2 m short were made (how far out, after a turn or not).
"Also STOP when d_h + lam * p+ < T" only adds STOPs, so replaying the log is exact for it: an episode
ends at the first step the rule fires, or as it ended. Distances are straight-line (the goal is near).

usage: stop_rule_from_log.py EPISODES.jsonl [METHOD]   (METHOD: default o4a)
"""
import bisect
import json
import math
import statistics
import sys

method = sys.argv[2] if len(sys.argv) > 2 else "o4a"
episodes = [e for e in map(json.loads, open(sys.argv[1])) if e["method"] == method]
if not episodes or "goal_distances" not in episodes[0] or not episodes[0]["poses"]:
    sys.exit(f"{sys.argv[1]}: no traced {method} episodes (run navigate eval without --no-trace)")


def metres_to_goal(e, k):
    p, g = e["poses"][k], e["goal"]
    return math.hypot(p[0] - g[0], p[1] - g[1])


def least_attractor(e, k):
    values = [a for a in e["attractors"][k] if a is not None]
    return min(values) if values else None


steps = [(metres_to_goal(e, k), e["goal_distances"][k], least_attractor(e, k))
         for e in episodes for k in range(len(e["poses"]))]
print(f"{len(episodes)} episodes, {len(steps)} steps; SR {sum(e['success'] for e in episodes) / len(episodes):.3f}")
print("metres to the goal | steps | median d_h | median p+")
for lo, hi in [(0, 0.5), (0.5, 1), (1, 1.5), (1.5, 2), (2, 3), (3, 5)]:
    band = [s for s in steps if lo <= s[0] < hi and s[2] is not None]
    if band:
        print(f"{lo}-{hi} | {len(band)} | {statistics.median(s[1] for s in band):.2f} | "
              f"{statistics.median(s[2] for s in band):.2f}")


def auc(near, far):  # P(a step within 1 m scores lower than one 1-2.5 m away), ties half
    far = sorted(far)
    wins = sum(bisect.bisect_left(far, v) + 0.5 * (bisect.bisect_right(far, v) - bisect.bisect_left(far, v))
               for v in near)
    return 1 - wins / len(near) / len(far)


candidates = [s for s in steps if s[1] < 6 and s[2] is not None]
near = [s for s in candidates if s[0] < 1]
far = [s for s in candidates if 1 <= s[0] < 2.5]
if near and far:
    print(f"steps with d_h < 6: {len(near)} within 1 m, {len(far)} 1-2.5 m away; AUC of d_h "
          f"{auc([s[1] for s in near], [s[1] for s in far]):.2f}, of p+ "
          f"{auc([s[2] for s in near], [s[2] for s in far]):.2f}, of d_h + p+/4 "
          f"{auc([s[1] + s[2] / 4 for s in near], [s[1] + s[2] / 4 for s in far]):.2f}")


def replay(lam, threshold):
    success = 0
    for e in episodes:
        fired = next((k for k in range(len(e["poses"])) if least_attractor(e, k) is not None
                      and e["goal_distances"][k] + lam * least_attractor(e, k) < threshold), None)
        success += e["success"] if fired is None else metres_to_goal(e, fired) < 1.0
    return success / len(episodes)


print("also STOP when d_h + lam p+ < T: SR by lam (rows) and T (columns 4 5 6 7 8)")
for lam in [0.1, 0.2, 0.3, 0.5]:
    print(lam, " ".join(f"{replay(lam, t):.3f}" for t in [4, 5, 6, 7, 8]))


# A veto ("no STOP while the attractor is above V") cannot be replayed (the episode would go on), but
# the STOPs it would have blocked can be counted: the least attractor of the last scored decision
# before each STOP, by how far from the goal (geodesic, the episode's dtg) the STOP was made.
stops = []
for e in episodes:
    if e["status"] != "reached":
        continue
    scored = [a for a in (least_attractor(e, k) for k in range(len(e["poses"]) - 1)) if a is not None]
    if scored:
        stops.append((e["dtg"], scored[-1]))
within = [a for d, a in stops if d < 1]
beyond = [a for d, a in stops if d >= 2]
if within and beyond:
    print(f"STOPs: {len(within)} within 1 m (median attractor before {statistics.median(within):.2f}), "
          f"{len(beyond)} > 2 m away ({statistics.median(beyond):.2f})")
    for v in [15, 20, 25, 30]:
        print(f"veto above {v}: blocks {sum(a > v for a in within)} within 1 m, {sum(a > v for a in beyond)} > 2 m away")


# The near misses: STOPs 1-2 m short (geodesic), how far out, and whether the decision before the STOP
# turned (the view swinging onto the goal view's heading) rather than moved.
TURNS = (2, 3)  # Action ids: kRotateLeft, kRotateRight (the log's last action is the STOP)
short = [e for e in episodes if e["status"] == "reached" and 1 <= e["dtg"] < 2]
if short:
    print(f"STOPs 1-2 m short: {len(short)}; within 1.1 m {sum(e['dtg'] < 1.1 for e in short)}, "
          f"within 1.25 m {sum(e['dtg'] < 1.25 for e in short)}; right after a turn "
          f"{sum(len(e['actions']) > 1 and e['actions'][-2] in TURNS for e in short)}")
