#!/usr/bin/python3
"""The graph a perfect f† would build: a graph.h5's chain edges plus ground-truth closures by the
dataset's poses, 2.0 per edge (one learned step). `o4a audit graph` on it gives the ceiling of the
shortest-path Spearman for that dataset.

Closures are, by default, every ordered pair of frames within 0.25 m and 15 degrees (the audit's
connectivity, which also joins frames side by side or behind one another); with --actions, only
the pairs (i, j) that one action takes i to: j 0.25 m ahead of i along i's heading, or turned
15 degrees in place (within 0.1 m and 5 degrees) — a directed graph whose shortest paths count
actions, heading included. With --action-count R, every ordered pair within R metres, weighted by
the actions it takes to get from i to j (turn to face j, walk, turn to j's heading; fractional)
times WEIGHT (the bundle's step_distance, so d_G stays in d_h units): the labels a p+ would need
to tell a good turn from a bad one.

usage: ground_truth_graph.py LEARNED_GRAPH.h5 DATA.h5 OUT.h5 [--actions | --action-count R WEIGHT]
       (one environment)
"""
import sys

import h5py
import numpy as np
from collected_data import one_environment
from scipy.spatial import cKDTree

FORWARD_M, TURN = 0.25, np.radians(15)

learned, data, out = sys.argv[1:4]
actions_only = "--actions" in sys.argv[4:]
count_radius = float(sys.argv[sys.argv.index("--action-count") + 1]) if "--action-count" in sys.argv else 0.0
step_weight = float(sys.argv[sys.argv.index("--action-count") + 2]) if count_radius else 2.0
with h5py.File(learned, "r") as g:
    chain = g["chain"][:].astype(bool)
    chain_edges, chain_actions = g["edges"][:][chain], g["action"][:][chain]
    attrs = dict(g.attrs)
with one_environment(data) as env:
    pose = env["gt/pose"][:]


def wrap(a):
    return (a + np.pi) % (2 * np.pi) - np.pi


weights = None
if count_radius:
    pairs = cKDTree(pose[:, :2]).query_pairs(count_radius, output_type="ndarray")
    pairs = np.concatenate([pairs, pairs[:, ::-1]])
    i, j = pairs[:, 0], pairs[:, 1]
    dx, dy = pose[j, 0] - pose[i, 0], pose[j, 1] - pose[i, 1]
    dist, bearing = np.hypot(dx, dy), np.arctan2(dy, dx)
    walk = np.abs(wrap(bearing - pose[i, 2])) + np.abs(wrap(pose[j, 2] - bearing))
    turn = np.where(dist < 0.05, np.abs(wrap(pose[j, 2] - pose[i, 2])), walk)
    closures, closure_actions = pairs, np.zeros(len(pairs), np.int8)
    weights = (turn / TURN + dist / FORWARD_M) * step_weight
elif actions_only:
    pairs = cKDTree(pose[:, :2]).query_pairs(FORWARD_M + 0.1, output_type="ndarray")
    pairs = np.concatenate([pairs, pairs[:, ::-1]])
    i, j = pairs[:, 0], pairs[:, 1]
    dx, dy = pose[j, 0] - pose[i, 0], pose[j, 1] - pose[i, 1]
    c, s = np.cos(pose[i, 2]), np.sin(pose[i, 2])
    ahead, left, turn = c * dx + s * dy, -s * dx + c * dy, wrap(pose[j, 2] - pose[i, 2])
    moved = np.hypot(ahead - FORWARD_M, left) <= 0.1
    still = np.hypot(ahead, left) <= 0.1
    label = np.zeros(len(pairs), np.int8)  # IK classes: 2 FORWARD, 3 LEFT, 4 RIGHT
    label[moved & (np.abs(turn) <= np.radians(5))] = 2
    label[still & (np.abs(turn - TURN) <= np.radians(5))] = 3
    label[still & (np.abs(turn + TURN) <= np.radians(5))] = 4
    closures, closure_actions = pairs[label > 0], label[label > 0] - 1
else:
    pairs = cKDTree(pose[:, :2]).query_pairs(0.25, output_type="ndarray")
    pairs = pairs[np.abs(wrap(pose[pairs[:, 0], 2] - pose[pairs[:, 1], 2])) <= TURN]
    closures = np.concatenate([pairs, pairs[:, ::-1]])
    closure_actions = np.zeros(len(closures), np.int8)
with h5py.File(out, "w") as o:
    for k, v in attrs.items():
        o.attrs[k] = v
    o["edges"] = np.concatenate([chain_edges, closures]).astype(np.int32)
    o["chain"] = np.concatenate([np.ones(len(chain_edges)), np.zeros(len(closures))]).astype(np.int8)
    o["action"] = np.concatenate([chain_actions, closure_actions]).astype(np.int8)
    closure_weights = np.full(len(closures), step_weight) if weights is None else weights
    o["weight"] = np.concatenate([np.full(len(chain_edges), step_weight), closure_weights]).astype(np.float32)
print(f"{len(chain_edges)} chain edges, {len(closures)} ground-truth closures -> {out}")
