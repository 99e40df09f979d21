#!/usr/bin/python3
"""Does a graph's shortest-path distance fall along a step forward that nears a goal?

What greedy navigation on p+ needs from the graph p+ learns: for steps forward of the dataset's
trajectories and random goal frames, the share where d_G(next, goal) < d_G(frame, goal) exactly
when the step brings the robot at least 0.15 m nearer in straight-line distance (steps that
change it by less are skipped). 0.5 is a coin. Test side: reads the ground-truth poses.

usage: graph_step_agreement.py GRAPH.h5 DATA.h5 [--unit-weights]   (one environment)
"""
import sys

import h5py
import numpy as np
from collected_data import one_environment
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

graph_path, data_path = sys.argv[1:3]
with h5py.File(graph_path, "r") as g:
    edges, weights = g["edges"][:], g["weight"][:]
with one_environment(data_path) as env:
    poses, actions = env["gt/pose"][:], env["action"][:]
if "--unit-weights" in sys.argv:
    weights = np.ones_like(weights)
n = len(poses)
rng = np.random.default_rng(0)
goals = rng.choice(n, 150, replace=False)
# Distances *to* each goal: Dijkstra from it on the reversed graph.
to_goal = dijkstra(csr_matrix((weights, (edges[:, 1], edges[:, 0])), shape=(n, n)), indices=goals)
forward = np.where(actions[:-1] == 1)[0]
agree = total = 0
for row, goal in enumerate(goals):
    t = rng.choice(forward, 200)
    before = np.linalg.norm(poses[t, :2] - poses[goal, :2], axis=1)
    after = np.linalg.norm(poses[t + 1, :2] - poses[goal, :2], axis=1)
    dg = to_goal[row, t + 1] - to_goal[row, t]
    ok = (np.abs(after - before) >= 0.15) & np.isfinite(dg)
    agree += int(((dg[ok] < 0) == (after[ok] < before[ok])).sum())
    total += int(ok.sum())
print(f"{graph_path}: d_G falls with the straight-line distance on {agree / total:.3f} of {total} steps forward")
