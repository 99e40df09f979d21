#!/usr/bin/python3
"""Diagnostics read off an `o4a navigate eval` episode log (OUT/episodes.jsonl): how and where a method's
episodes fail, what the stop rule could tell, and whether p+ points the right way where agents get lost.

Subcommands (each has --help):
  failures LOG             failures bin by bin and over all bins: status, kind, final distance, path length
  boxes LOG... --box ...   failures by the box the goal lies in (and the way it faces, --facing)
  stop-rule LOG            what d_h and p+ tell near the goal, replayed extra STOP rules, the near misses (traced log)
  attractor LOG MAP BOX    inside a box, how often p+ ranks FORWARD first when it truly nears the goal (traced log)
  paired BASE LOG...       SR (and SPL) change against BASE over the same episodes (one seed, one episode count),
                           with its 95 % interval: far narrower than two independent intervals

Failure kinds: "STOP < 2 m" a STOP short of the goal, "STOP >= 2 m" a STOP at a look-alike, "passed" the goal
passed within 1 m without a STOP and out of steps, "lost" never within 1 m. Some subcommands read the
ground-truth map or dataset: analysis side only, never part of learning or navigation.
"""
import bisect
import collections
import math
import statistics

import numpy as np
from common import (add_box_arguments, box_of, faces_across, fail, kind_counts, one_environment, parse_boxes,
                    read_episodes, read_grid, subcommand_parser)

TURNS = (2, 3)  # action ids of ROTATE_LEFT / ROTATE_RIGHT (core/pose.h)
FORWARD = 1  # action id; a decision's candidates are logged FORWARD, LEFT, RIGHT
AGENT_RADIUS_M, STEP_M = 0.18, 0.25  # the simulator's defaults


def failures(args):
    episodes = read_episodes(args.log, args.method)
    for b in ["easy", "medium", "hard", "very_hard", "all"]:
        es = [e for e in episodes if b in (e["bin"], "all")]
        if not es:
            continue
        failed = [e for e in es if not e["success"]]
        line = f"{b}: {len(es)} episodes, d0 median {statistics.median(e['d0'] for e in es):.1f} m, {len(failed)} failed"
        if failed:
            status = collections.Counter(e["status"] for e in failed)
            line += (" (" + ", ".join(f"{k} {v}" for k, v in sorted(status.items())) + ")"
                     f", final DTG median {statistics.median(e['dtg'] for e in failed):.1f} m"
                     f", path median {statistics.median(e['path_length'] for e in failed):.1f} m"
                     f"; {kind_counts(failed)}")
        print(line)


def boxes(args):
    bx = parse_boxes(args.box)
    names = [b[0] for b in bx] + ["other"]

    def group_of(goal):
        """(box index, "across" / "along" / ""): the group a goal is counted in, in print order."""
        name = box_of(bx, goal[0], goal[1])
        if not args.facing or name == "other":
            return names.index(name), ""
        return names.index(name), "across" if faces_across(bx[names.index(name)], goal[2]) else "along"

    groups = {}
    for e in read_episodes(args.logs, args.method):
        if "goal_coverage" not in e:
            fail(f"{', '.join(args.logs)}: episodes without goal_coverage (evaluate with --data DATA.h5)")
        groups.setdefault(group_of(e["goal"]), []).append(e)
    frames = {}
    if args.data:
        with one_environment(args.data) as env:  # the boxes are one map's world metres
            poses = env["gt/pose"][:]
        for x, y in poses[:, :2]:
            name = box_of(bx, x, y)
            frames[name] = frames.get(name, 0) + 1
    for group in sorted(groups):
        es, name = groups[group], names[group[0]]
        success = np.array([e["success"] for e in es], dtype=float)
        cover = np.array([e["goal_coverage"] for e in es])
        failed = [e for e in es if not e["success"]]
        covered = cover >= 10
        end = f", failures end {np.median([e['dtg'] for e in failed]):.1f} m from the goal (median)" if failed else ""
        line = (f"{' '.join([name, group[1]]).strip()}: {len(es)} goals, failed {1 - success.mean():.2f}{end}, "
                f"cover median {np.median(cover):.0f}, "
                f"SR with 10+ frames {success[covered].mean() if covered.any() else float('nan'):.2f} ({covered.sum()})")
        print(line + (f", {frames.get(name, 0)} frames in the box" if args.data else ""))
        if failed:
            print("    failures: " + kind_counts(failed))


def stop_rule(args):
    episodes = read_episodes(args.log, args.method, traced=True)
    if "goal_distances" not in episodes[0]:
        fail(f"{args.log}: the episodes hold no goal_distances (an older log; rerun the evaluation)")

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

    # "Also STOP when d_h + lam * p+ < T" only adds STOPs, so replaying the log is exact for it: an episode
    # ends at the first step the rule fires, or as it ended. Distances are straight-line (the goal is near).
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

    # A veto ("no STOP while the attractor is above V") cannot be replayed (the episode would go on), but the
    # STOPs it would block can be counted: the least attractor of the last scored decision before each STOP.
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
    short = [e for e in episodes if e["status"] == "reached" and 1 <= e["dtg"] < 2]
    if short:
        print(f"STOPs 1-2 m short: {len(short)}; within 1.1 m {sum(e['dtg'] < 1.1 for e in short)}, "
              f"within 1.25 m {sum(e['dtg'] < 1.25 for e in short)}; right after a turn "
              f"{sum(len(e['actions']) > 1 and e['actions'][-2] in TURNS for e in short)}")


def attractor(args):
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import dijkstra

    x0, x1, y0, y1 = args.box
    episodes = read_episodes(args.log, args.method, only_bin=args.bin, traced=True)
    image, res, origin = read_grid(args.map)
    rows, cols = image.shape
    grow = int(math.ceil(AGENT_RADIUS_M / res))
    occupied = image < 100
    blocked = occupied.copy()
    for dy in range(-grow, grow + 1):
        for dx in range(-grow, grow + 1):
            if dx * dx + dy * dy <= grow * grow:
                blocked |= np.roll(np.roll(occupied, dy, 0), dx, 1)

    def cell(x, y):
        return rows - 1 - int((y - origin[1]) / res), int((x - origin[0]) / res)

    # The free cells as an 8-connected graph (edge lengths in metres), built once; one Dijkstra a goal.
    free = np.flatnonzero(~blocked.ravel())
    index = np.full(rows * cols, -1)
    index[free] = np.arange(len(free))
    edge_from, edge_to, edge_m = [], [], []
    for dy, dx in ((0, 1), (1, -1), (1, 0), (1, 1)):
        r, c = np.divmod(free, cols)
        r2, c2 = r + dy, c + dx
        inside = (r2 >= 0) & (r2 < rows) & (c2 >= 0) & (c2 < cols)
        other = np.full(len(free), -1)
        other[inside] = index[r2[inside] * cols + c2[inside]]
        keep = other >= 0
        edge_from.append(np.flatnonzero(keep))
        edge_to.append(other[keep])
        edge_m.append(np.full(keep.sum(), math.hypot(dy, dx) * res))
    grid = csr_matrix((np.concatenate(edge_m), (np.concatenate(edge_from), np.concatenate(edge_to))),
                      shape=(len(free), len(free)))

    def geodesic_field(x, y):
        """True geodesic distance (m) from (x, y) to every cell (inf where walled or unreachable)."""
        i, j = cell(x, y)
        if not (0 <= i < rows and 0 <= j < cols) or index[i * cols + j] < 0:
            fail(f"{args.log}: goal ({x:.2f}, {y:.2f}) is not on a free cell of {args.map}: not that map's log?")
        field = np.full(rows * cols, np.inf)
        field[free] = dijkstra(grid, directed=False, indices=index[i * cols + j])
        return field.reshape(rows, cols)

    def at(field, x, y):
        i, j = cell(x, y)
        return field[i, j] if 0 <= i < rows and 0 <= j < cols else math.inf

    field_error = []  # |grid geodesic - the simulator's| at the episodes' starts and ends, metres
    count = {"episodes": 0, "masked": 0, "right": 0, "right_pplus": 0, "right_chosen": 0,
             "wrong": 0, "wrong_pplus": 0, "wrong_chosen": 0}
    for e in episodes:
        lost = e["status"] == "timeout" and e["ssr"] == 0
        if lost != (args.episodes == "lost") or (args.episodes == "success" and not e["success"]):
            continue
        count["episodes"] += 1
        field = geodesic_field(*e["goal"][:2])
        # The log's true geodesics, from the simulator: d0 at the start, dtg where the episode ended.
        field_error += [abs(at(field, *e["start"][:2]) - e["d0"]), abs(at(field, *e["poses"][-1][:2]) - e["dtg"])]
        for (x, y, heading), action, attr, potential in zip(e["poses"], e["actions"], e["attractors"], e["potentials"]):
            if not attr or not (x0 < x < x1 and y0 < y < y1):
                continue  # a STOP (no candidates scored) or outside the box
            if potential[0] is None:  # FORWARD masked: the potential is +inf
                count["masked"] += 1
                continue
            gain = at(field, x, y) - at(field, x + STEP_M * math.cos(heading), y + STEP_M * math.sin(heading))
            case = "right" if gain >= STEP_M / 2 else "wrong"
            count[case] += 1
            count[case + "_pplus"] += int(np.argmin(attr)) == 0
            count[case + "_chosen"] += action == FORWARD

    def share(k, n):
        return f"{count[k] / count[n]:.2f} ({count[k]} of {count[n]})" if count[n] else "-"

    print(f"{count['episodes']} {args.episodes} episode(s); decisions in the box: {count['right']} with FORWARD right, "
          f"{count['wrong']} with FORWARD wrong, {count['masked']} with FORWARD masked")
    print(f"FORWARD right: p+ ranks it first {share('right_pplus', 'right')}, chosen {share('right_chosen', 'right')}")
    print(f"FORWARD wrong: p+ ranks it first {share('wrong_pplus', 'wrong')}, chosen {share('wrong_chosen', 'wrong')}")
    if field_error:
        print(f"grid geodesics against the simulator's at the episodes' starts and ends: median error "
              f"{np.median(field_error):.3f} m, max {np.max(field_error):.3f} m")


def paired(args):
    def by_episode(path):
        # An evaluation's episodes come in one order per method and bin: the k-th of a bin is one episode.
        out, count = {}, collections.Counter()
        for e in read_episodes(path, args.method):
            out[(e["bin"], count[e["bin"]])] = e
            count[e["bin"]] += 1
        return out

    base = by_episode(args.base)
    for path in args.logs:
        other = by_episode(path)
        if base.keys() != other.keys():
            fail(f"{path}: other episodes than {args.base} (another episode count per bin?)")
        for key in base:
            if base[key]["start"] != other[key]["start"] or base[key]["goal"] != other[key]["goal"]:
                fail(f"{path}: episode {key[1]} of bin {key[0]} starts or ends elsewhere than in {args.base} "
                     "(another seed or map?)")
        for metric in ("success", "spl"):
            d = [other[k][metric] - base[k][metric] for k in base]
            n = len(d)
            mean = sum(d) / n
            half = 1.96 * statistics.stdev(d) / math.sqrt(n) if n > 1 else float("nan")
            print(f"{path}: {metric} {sum(base[k][metric] for k in base) / n:.3f} -> "
                  f"{sum(other[k][metric] for k in base) / n:.3f}, paired change {mean:+.3f} +- {half:.3f} "
                  f"({n} episodes)")


def main():
    parser, sub = subcommand_parser(__doc__)

    p = sub.add_parser("failures", help="how a method's episodes fail, bin by bin (any log)")
    p.add_argument("log", help="episodes.jsonl")
    p.add_argument("--method", default="o4a")
    p.set_defaults(run=failures)

    p = sub.add_parser("boxes", help="where a method's episodes fail, by the box the goal lies in",
                       description="Per box of the map (and, with --facing, per way the goal faces in it: 'across' "
                       "within 45 degrees of the box's short side, in a corridor facing a wall; 'along' otherwise): the "
                       "share of failed goals, the goals' cover (the log's goal_coverage: frames within 0.5 m and 30 "
                       "degrees, written when the evaluation had --data) and the SR of those covered by 10+ frames, the "
                       "failures' median final distance and kinds; with --data, the dataset's frames in each box.")
    p.add_argument("logs", nargs="+", metavar="LOG", help="episodes.jsonl (several are pooled)")
    add_box_arguments(p, required=True)
    p.add_argument("--method", default="o4a")
    p.add_argument("--data", help="the bundle's dataset (DATA.h5), to count its frames per box")
    p.set_defaults(run=boxes)

    p = sub.add_parser("stop-rule", help="what the stop rule could tell (a traced log)",
                       description="d_h to the goal by metres to it; how well d_h, p+ and d_h + p+/4 tell a step within "
                       "1 m of the goal from one 1-2.5 m away (AUC); the SR of the extra rule 'also STOP when d_h + lam p+ "
                       "< T', replayed exactly; the STOPs a veto by the attractor would block; the STOPs 1-2 m short. "
                       "Needs a log of `o4a navigate eval` without --no-trace.")
    p.add_argument("log", help="episodes.jsonl")
    p.add_argument("--method", default="o4a")
    p.set_defaults(run=stop_rule)

    p = sub.add_parser("attractor", help="whether p+ points the way inside a box (a traced log and the map)",
                       description="For every decision of the chosen episodes taken inside the box, FORWARD is 'right' "
                       "when it brings the robot at least half a step nearer the goal by the true geodesic (Dijkstra on "
                       "the map's grid, walls grown by the agent's radius; checked against the log's d0 and final "
                       "distance), 'wrong' otherwise. Prints how often p+ alone ranks FORWARD first in each case and how "
                       "often the potential chose it; decisions with FORWARD masked by the laser are counted apart.")
    p.add_argument("log", help="episodes.jsonl (traced)")
    p.add_argument("map", help="the map: its YAML, or a built-in map's name")
    p.add_argument("box", type=float, nargs=4, metavar=("X0", "X1", "Y0", "Y1"), help="the box, world metres")
    p.add_argument("--bin", choices=("easy", "medium", "hard", "very_hard"))
    p.add_argument("--episodes", choices=("lost", "success"), default="lost",
                   help="lost: out of steps, never within 1 m (default); success: the successful ones")
    p.add_argument("--method", default="o4a")
    p.set_defaults(run=attractor)

    p = sub.add_parser("paired", help="SR and SPL changes against a base evaluation over the same episodes",
                       description="Two evaluations of one bundle's episodes (the same map, seed and episodes per bin; "
                       "other settings): the mean change of success and SPL per episode and its 95 % interval "
                       "(1.96 standard errors of the paired differences). Exits if the episodes differ.")
    p.add_argument("base", help="episodes.jsonl of the base setting")
    p.add_argument("logs", nargs="+", metavar="LOG", help="episodes.jsonl of the other settings")
    p.add_argument("--method", default="o4a")
    p.set_defaults(run=paired)

    args = parser.parse_args()
    args.run(args)


if __name__ == "__main__":
    main()
