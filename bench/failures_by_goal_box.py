#!/usr/bin/python3
"""Where a method's episodes fail, by the box its goal lies in: the share of failures, and the goals'
cover (frames within 0.5 m and 30 degrees, the episode log's goal_coverage) with the SR of the goals
covered by 10 frames or more, the failures' median final distance to the goal and their kinds (a STOP
within 2 m of the goal, a STOP farther, the goal passed within 1 m without a STOP, lost: never within 1 m);
with --data, the dataset's frames in each box. A goal in no box counts as "other"; boxes are tried in order.
With --facing, a box's goals are split by the way they face: "across" within 45 degrees of the box's short
side's direction (in a corridor, facing one of its walls), "along" otherwise.

usage: failures_by_goal_box.py EPISODES.jsonl [EPISODES.jsonl ...] --box NAME X0 X1 Y0 Y1 [--box ...]
       [--method M] [--data DATA.h5] [--facing]   (world metres)
"""
import argparse
import json
import math

import numpy as np

parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
parser.add_argument("logs", nargs="+")
parser.add_argument("--box", nargs=5, action="append", required=True, metavar=("NAME", "X0", "X1", "Y0", "Y1"))
parser.add_argument("--method", default="o4a")
parser.add_argument("--data")
parser.add_argument("--facing", action="store_true")
args = parser.parse_args()
boxes = [(b[0], *map(float, b[1:])) for b in args.box]


def box_of(x, y):
    for name, x0, x1, y0, y1 in boxes:
        if x0 <= x <= x1 and y0 <= y <= y1:
            return name
    return "other"


def group_of(goal):
    name = box_of(goal[0], goal[1])
    if not args.facing or name == "other":
        return name
    _, x0, x1, y0, y1 = next(b for b in boxes if b[0] == name)
    across_is_y = (x1 - x0) >= (y1 - y0)  # a box long in x is crossed along y
    facing_y = abs(math.sin(goal[2])) > math.sin(math.radians(45))
    return name + (" across" if facing_y == across_is_y else " along")


def failure_kind(e):
    if e["status"] == "reached":
        return "STOP < 2 m" if e["dtg"] < 2 else "STOP >= 2 m"
    return "passed" if e["ssr"] > 0 else "lost"


rows, kinds = {}, {}
for path in args.logs:
    for line in open(path):
        e = json.loads(line)
        if e["method"] == args.method:
            group = group_of(e["goal"])
            rows.setdefault(group, []).append((e["success"], e["goal_coverage"], e["dtg"]))
            if not e["success"]:
                kinds.setdefault(group, []).append(failure_kind(e))
frames = {}
if args.data:
    import h5py
    with h5py.File(args.data, "r") as f:
        poses = np.concatenate([env["gt/pose"][:] for env in f["envs"].values()])
    for x, y in poses[:, :2]:
        name = box_of(x, y)
        frames[name] = frames.get(name, 0) + 1
for name in sorted(rows, key=lambda g: (([b[0] for b in boxes] + ["other"]).index(g.split(" ")[0]), g)):
    r = np.array(rows[name], dtype=float)
    covered = r[:, 1] >= 10
    failed = r[:, 0] < 1
    end = f", failures end {np.median(r[failed, 2]):.1f} m from the goal (median)" if failed.any() else ""
    line = (f"{name}: {len(r)} goals, failed {1 - r[:, 0].mean():.2f}{end}, cover median {np.median(r[:, 1]):.0f}, "
            f"SR with 10+ frames {r[covered, 0].mean() if covered.any() else float('nan'):.2f} ({covered.sum()})")
    print(line + (f", {frames.get(name.split(' ')[0], 0)} frames in the box" if args.data else ""))
    if failed.any():
        print("    failures: " + ", ".join(f"{k} {kinds[name].count(k)}" for k in ["STOP < 2 m", "STOP >= 2 m", "passed", "lost"]))
