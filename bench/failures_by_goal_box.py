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

import numpy as np
from collected_data import one_environment
from goal_boxes import add_box_arguments, box_of, faces_across, kind_counts, parse_boxes

parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
parser.add_argument("logs", nargs="+")
add_box_arguments(parser, required=True)
parser.add_argument("--method", default="o4a")
parser.add_argument("--data")
args = parser.parse_args()
boxes = parse_boxes(args.box)
names = [b[0] for b in boxes] + ["other"]


def group_of(goal):
    """(box index, "across" / "along" / ""): the group a goal is counted in, in print order."""
    name = box_of(boxes, goal[0], goal[1])
    if not args.facing or name == "other":
        return names.index(name), ""
    return names.index(name), "across" if faces_across(boxes[names.index(name)], goal[2]) else "along"


episodes = {}
for path in args.logs:
    for line in open(path):
        e = json.loads(line)
        if e["method"] == args.method:
            episodes.setdefault(group_of(e["goal"]), []).append(e)
frames = {}
if args.data:
    with one_environment(args.data) as env:  # the boxes are one map's world metres
        poses = env["gt/pose"][:]
    for x, y in poses[:, :2]:
        name = box_of(boxes, x, y)
        frames[name] = frames.get(name, 0) + 1
for group in sorted(episodes):
    es, name = episodes[group], names[group[0]]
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
