#!/usr/bin/python3
"""What a graph's loop closures join, by the dataset's ground-truth poses: frames one action apart
(STOP, FORWARD, LEFT, RIGHT within 0.1 m and 5 degrees), frames within 0.25 m / 15 degrees that no
action joins (side by side, behind), and the rest; and, per action f† named, how often it is right.

usage: closure_kinds.py GRAPH.h5 DATA.h5   (one environment)
"""
import sys

import h5py
import numpy as np
from collected_data import one_environment

graph, data = sys.argv[1:3]
with one_environment(data) as env:
    pose = env["gt/pose"][:]
with h5py.File(graph, "r") as g:
    closure = ~g["chain"][:].astype(bool)
    edges, action = g["edges"][:][closure], g["action"][:][closure]
if len(pose) <= edges.max(initial=0):
    sys.exit(f"{graph} has nodes beyond the {len(pose)} frames of {data}")


def wrap(a):
    return (a + np.pi) % (2 * np.pi) - np.pi


i, j = edges[:, 0], edges[:, 1]
dx, dy = pose[j, 0] - pose[i, 0], pose[j, 1] - pose[i, 1]
c, s = np.cos(pose[i, 2]), np.sin(pose[i, 2])
ahead, left, turn = c * dx + s * dy, -s * dx + c * dy, wrap(pose[j, 2] - pose[i, 2])
step, tol = np.radians(15), np.radians(5)
still, forward = np.hypot(ahead, left) <= 0.1, np.hypot(ahead - 0.25, left) <= 0.1
kinds = {  # by action id: 0 STOP, 1 FORWARD, 2 LEFT, 3 RIGHT
    0: still & (np.abs(turn) <= tol), 1: forward & (np.abs(turn) <= tol),
    2: still & (np.abs(turn - step) <= tol), 3: still & (np.abs(turn + step) <= tol)}
one_action = np.logical_or.reduce(list(kinds.values()))
near = (np.hypot(dx, dy) <= 0.25) & (np.abs(turn) <= step)
print(f"{len(edges)} loop closures: one action apart {one_action.mean():.3f}, within 0.25 m / 15 deg but no action "
      f"{(near & ~one_action).mean():.3f}, further {(~near & ~one_action).mean():.3f}")
for a, name in enumerate(["STOP", "FORWARD", "LEFT", "RIGHT"]):
    m = action == a
    if m.any():
        print(f"  f† says {name}: {m.sum()} edges, right {kinds[a][m].mean():.3f}, one action apart "
              f"{one_action[m].mean():.3f}, no action {(near & ~one_action)[m].mean():.3f}, further "
              f"{(~near & ~one_action)[m].mean():.3f}")
