#!/usr/bin/python3
"""How right a graph's loop closures are, by the action f† named for them: the share of closures
(E_p minus the chain) whose frames are truly one action apart (<= 0.25 m and <= 15 degrees, with the
audit's default tolerance: 0.30 m, 17 degrees), and how far apart the wrong ones are. A test-side
script: it reads the ground-truth poses of the dataset, which learn/ never does.

usage: closure_precision_by_action.py GRAPH.h5 DATA.h5   (DATA.h5: the graph's dataset, of one map)
"""
import sys

import h5py
import numpy as np
from collected_data import one_environment

if len(sys.argv) != 3:
    sys.exit(__doc__)
graph_path, data_path = sys.argv[1:3]
with one_environment(data_path) as env:
    poses = env["gt/pose"][:]
with h5py.File(graph_path, "r") as g:
    chain = g["chain"][:].astype(bool)
    edges, actions = g["edges"][:][~chain], g["action"][:][~chain]
source, target = poses[edges[:, 0]], poses[edges[:, 1]]
distance = np.hypot(*(target[:, :2] - source[:, :2]).T)
turn = np.degrees(np.abs((target[:, 2] - source[:, 2] + np.pi) % (2 * np.pi) - np.pi))
right = (distance <= 0.30) & (turn <= 17)
print(f"{len(edges)} closures, precision {right.mean():.3f}")
print("| f† action | closures | precision | median distance of the wrong ones (m) | median turn (°) |")
print("|---|---:|---:|---:|---:|")
for a, name in enumerate(["STOP", "FORWARD", "LEFT", "RIGHT"]):
    m = actions == a
    if m.any():
        wrong = m & ~right
        print(f"| {name} | {m.sum()} | {right[m].mean():.3f} | {np.median(distance[wrong]) if wrong.any() else 0:.2f} | "
              f"{np.median(turn[wrong]) if wrong.any() else 0:.1f} |")
