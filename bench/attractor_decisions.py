#!/usr/bin/python3
"""Whether p+ points the right way where a method's episodes are lost, read off an episode log
(`o4a navigate eval` without --no-trace) and the map's true geodesics.

For every decision of the chosen episodes taken at a pose inside a box, FORWARD is "right" when it
brings the robot at least half a step (0.125 m) nearer the goal by the true geodesic (a grid
Dijkstra on the map, walls grown by the agent's radius), "wrong" otherwise. Printed: how often p+
(the attractor alone) ranks FORWARD first in each case, and how often the potential chose it.
Decisions with FORWARD masked by the laser are counted apart. A p+ that tells the two cases apart
ranks FORWARD first far more often when it is right.

usage: attractor_decisions.py EPISODES.jsonl MAP.yaml X0 X1 Y0 Y1 [--bin BIN] [--episodes lost|success]
       [--method NAME]   (box in world metres; BIN default all; lost: out of steps, never within 1 m)
"""
import argparse
import heapq
import json
import math

import numpy as np
from map_grid import read_grid

AGENT_RADIUS_M, STEP_M = 0.18, 0.25  # sim defaults (sim/simulator.h)
FORWARD = 1  # action id (core/pose.h); candidates are logged FORWARD, LEFT, RIGHT

parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
parser.add_argument("log")
parser.add_argument("map_yaml")
parser.add_argument("box", type=float, nargs=4, metavar=("X0", "X1", "Y0", "Y1"))
parser.add_argument("--bin")
parser.add_argument("--episodes", choices=("lost", "success"), default="lost")
parser.add_argument("--method", default="o4a")
args = parser.parse_args()
x0, x1, y0, y1 = args.box

image, res, origin = read_grid(args.map_yaml)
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


def geodesic_field(x, y):
    """True geodesic distance (m) from (x, y) to every free cell: 8-connected Dijkstra."""
    field = np.full((rows, cols), np.inf)
    start = cell(x, y)
    field[start] = 0.0
    queue = [(0.0, start)]
    steps = [(dy, dx, math.hypot(dy, dx) * res) for dy in (-1, 0, 1) for dx in (-1, 0, 1) if dy or dx]
    while queue:
        d, (i, j) = heapq.heappop(queue)
        if d > field[i, j]:
            continue
        for dy, dx, c in steps:
            a, b = i + dy, j + dx
            if 0 <= a < rows and 0 <= b < cols and not blocked[a, b] and d + c < field[a, b]:
                field[a, b] = d + c
                heapq.heappush(queue, (d + c, (a, b)))
    return field


def at(field, x, y):
    i, j = cell(x, y)
    return field[i, j] if 0 <= i < rows and 0 <= j < cols else math.inf


count = {"episodes": 0, "masked": 0, "right": 0, "right_pplus": 0, "right_chosen": 0,
         "wrong": 0, "wrong_pplus": 0, "wrong_chosen": 0}
for e in map(json.loads, open(args.log)):
    if e["method"] != args.method or (args.bin and e["bin"] != args.bin):
        continue
    lost = e["status"] == "timeout" and e["ssr"] == 0
    if lost != (args.episodes == "lost"):
        continue
    if args.episodes == "success" and not e["success"]:
        continue
    if not e["poses"] or "attractors" not in e:
        raise SystemExit(f"{args.log}: episodes without poses; rerun the evaluation without --no-trace")
    count["episodes"] += 1
    field = geodesic_field(*e["goal"][:2])
    for (x, y, heading), action, attractor, potential in zip(e["poses"], e["actions"], e["attractors"],
                                                           e["potentials"]):
        if not attractor or not (x0 < x < x1 and y0 < y < y1):
            continue  # a STOP (no candidates scored) or outside the box
        if potential[0] is None:  # FORWARD masked: the potential is +inf
            count["masked"] += 1
            continue
        gain = at(field, x, y) - at(field, x + STEP_M * math.cos(heading), y + STEP_M * math.sin(heading))
        case = "right" if gain >= STEP_M / 2 else "wrong"
        count[case] += 1
        count[case + "_pplus"] += int(np.argmin(attractor)) == 0
        count[case + "_chosen"] += action == FORWARD


def share(k, n):
    return f"{count[k] / count[n]:.2f} ({count[k]} of {count[n]})" if count[n] else "–"


print(f"{count['episodes']} {args.episodes} episode(s); decisions in the box: {count['right']} with FORWARD right, "
      f"{count['wrong']} with FORWARD wrong, {count['masked']} with FORWARD masked")
print(f"FORWARD right: p+ ranks it first {share('right_pplus', 'right')}, chosen {share('right_chosen', 'right')}")
print(f"FORWARD wrong: p+ ranks it first {share('wrong_pplus', 'wrong')}, chosen {share('wrong_chosen', 'wrong')}")
