#!/usr/bin/python3
"""Whether p+ points the right way where a method's episodes are lost, read off an episode log
(`o4a navigate eval` without --no-trace) and the map's true geodesics.

For every decision of the chosen episodes taken at a pose inside a box, FORWARD is "right" when it
brings the robot at least half a step (0.125 m) nearer the goal by the true geodesic (SciPy's
Dijkstra on the map's grid, walls grown by the agent's radius; checked against the simulator's
geodesics the log holds, d0 and the final distance), "wrong" otherwise. Printed: how often p+
(the attractor alone) ranks FORWARD first in each case, and how often the potential chose it.
Decisions with FORWARD masked by the laser are counted apart. A p+ that tells the two cases apart
ranks FORWARD first far more often when it is right.

usage: attractor_decisions.py EPISODES.jsonl MAP.yaml X0 X1 Y0 Y1 [--bin BIN] [--episodes lost|success]
       [--method NAME]   (box in world metres; BIN default all; lost: out of steps, never within 1 m)
"""
import argparse
import json
import math

import numpy as np
from map_grid import read_grid
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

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
    if index[i * cols + j] < 0:
        raise SystemExit(f"{args.log}: goal ({x:.2f}, {y:.2f}) is not on a free cell of {args.map_yaml}")
    field = np.full(rows * cols, np.inf)
    field[free] = dijkstra(grid, directed=False, indices=index[i * cols + j])
    return field.reshape(rows, cols)


def at(field, x, y):
    i, j = cell(x, y)
    return field[i, j] if 0 <= i < rows and 0 <= j < cols else math.inf


field_error = []  # |grid geodesic - the simulator's| at the episodes' starts and ends, metres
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
    # The log's true geodesics, from the simulator: d0 at the start, dtg where the episode ended.
    field_error += [abs(at(field, *e["start"][:2]) - e["d0"]), abs(at(field, *e["poses"][-1][:2]) - e["dtg"])]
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
if field_error:
    print(f"grid geodesics against the simulator's at the episodes' starts and ends: median error {np.median(field_error):.3f} m, "
          f"max {np.max(field_error):.3f} m")
