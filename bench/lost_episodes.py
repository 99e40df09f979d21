#!/usr/bin/python3
"""Where a method's lost episodes (out of steps, never within 1 m of the goal) spend their steps,
read off an episode log (`o4a navigate eval` without --no-trace): for each, the share of its poses
inside a box of the map and the share of its decisions that are turns.

usage: lost_episodes.py EPISODES.jsonl X0 X1 Y0 Y1 [--bin BIN] [--method NAME]
    (box in world metres; BIN: easy | medium | hard | very_hard, default all; NAME: default o4a)
"""
import argparse
import json

TURNS = (2, 3)  # Action ids of ROTATE_LEFT / ROTATE_RIGHT (core/pose.h)

parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
parser.add_argument("log")
parser.add_argument("box", type=float, nargs=4, metavar=("X0", "X1", "Y0", "Y1"))
parser.add_argument("--bin")
parser.add_argument("--method", default="o4a")
args = parser.parse_args()
x0, x1, y0, y1 = args.box

lost = []
for e in map(json.loads, open(args.log)):
    if e["method"] != args.method or (args.bin and e["bin"] != args.bin):
        continue
    if e["status"] != "timeout" or e["ssr"] > 0:
        continue
    if not e["poses"]:
        raise SystemExit(f"{args.log}: episodes without poses; rerun the evaluation without --no-trace")
    inside = sum(1 for p in e["poses"] if x0 < p[0] < x1 and y0 < p[1] < y1) / len(e["poses"])
    turns = sum(1 for a in e["actions"] if a in TURNS) / len(e["actions"])
    lost.append((inside, turns, e))
for inside, turns, e in sorted(lost, key=lambda t: -t[0]):
    print(f"{e['bin']:9s} start ({e['start'][0]:5.1f}, {e['start'][1]:4.1f}) goal ({e['goal'][0]:5.1f}, "
          f"{e['goal'][1]:4.1f})  in the box {inside:.2f}  turns {turns:.2f}  final distance {e['dtg']:.1f} m")
print(f"{len(lost)} lost episode(s); {sum(1 for t in lost if t[0] >= 0.4)} spend 40 % or more of their steps in the box")
