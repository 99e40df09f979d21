#!/usr/bin/python3
"""Where a method's episodes fail, by the box its goal lies in: the share of failures, and the goals'
cover (frames within 0.5 m and 30 degrees, the episode log's goal_coverage) with the SR of the goals
covered by 10 frames or more, and the failures' median final distance to the goal; with --data, the dataset's frames in each box. A goal in no box counts
as "other"; boxes are tried in order.

usage: failures_by_goal_box.py EPISODES.jsonl [EPISODES.jsonl ...] --box NAME X0 X1 Y0 Y1 [--box ...]
       [--method M] [--data DATA.h5]   (world metres)
"""
import argparse
import json

import numpy as np

parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
parser.add_argument("logs", nargs="+")
parser.add_argument("--box", nargs=5, action="append", required=True, metavar=("NAME", "X0", "X1", "Y0", "Y1"))
parser.add_argument("--method", default="o4a")
parser.add_argument("--data")
args = parser.parse_args()
boxes = [(b[0], *map(float, b[1:])) for b in args.box]


def box_of(x, y):
    for name, x0, x1, y0, y1 in boxes:
        if x0 <= x <= x1 and y0 <= y <= y1:
            return name
    return "other"


rows = {}
for path in args.logs:
    for line in open(path):
        e = json.loads(line)
        if e["method"] == args.method:
            rows.setdefault(box_of(*e["goal"][:2]), []).append((e["success"], e["goal_coverage"], e["dtg"]))
frames = {}
if args.data:
    import h5py
    with h5py.File(args.data, "r") as f:
        poses = np.concatenate([env["gt/pose"][:] for env in f["envs"].values()])
    for x, y in poses[:, :2]:
        name = box_of(x, y)
        frames[name] = frames.get(name, 0) + 1
for name in [b[0] for b in boxes] + ["other"]:
    if name not in rows:
        continue
    r = np.array(rows[name], dtype=float)
    covered = r[:, 1] >= 10
    failed = r[:, 0] < 1
    end = f", failures end {np.median(r[failed, 2]):.1f} m from the goal (median)" if failed.any() else ""
    line = (f"{name}: {len(r)} goals, failed {1 - r[:, 0].mean():.2f}{end}, cover median {np.median(r[:, 1]):.0f}, "
            f"SR with 10+ frames {r[covered, 0].mean() if covered.any() else float('nan'):.2f} ({covered.sum()})")
    print(line + (f", {frames.get(name, 0)} frames" if args.data else ""))
