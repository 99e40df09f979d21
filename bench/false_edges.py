#!/usr/bin/python3
"""Where a learned graph's false edges are: the non-chain edges whose frames are more than 0.75 m
apart by the dataset's ground-truth poses (the near-miss bound of bench/without_false_edges.py), by
length, and the pairs of places (1 m cells) they join most often, and the pairs of trajectories holding most of them with the
true closures (<= 0.30 m apart) between the same two. Wormholes between two look-alike places show up
as one pair of cells holding many edges; a pair of trajectories registered on false closures alone
as a pair with none true.

usage: false_edges.py LEARNED_GRAPH.h5 DATA.h5 [--top K]   (one environment)
"""
import argparse
import collections

import h5py
import numpy as np
from collected_data import one_environment

NEAR_MISS_M = 0.75
TRUE_M = 0.30  # the audit's 0.25 m plus its tolerance

parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
parser.add_argument("graph")
parser.add_argument("data")
parser.add_argument("--top", type=int, default=10)
args = parser.parse_args()
with one_environment(args.data) as env:
    poses = env["gt/pose"][:]
    trajectory = np.repeat(np.arange(len(env["traj_start"])), env["traj_length"][:])
with h5py.File(args.graph, "r") as g:
    edges, chain = g["edges"][:], g["chain"][:].astype(bool)
if edges.max() >= len(poses):
    raise SystemExit(f"{args.graph}: node {edges.max()} but {args.data} has {len(poses)} frames: not its graph")
i, j = edges[:, 0], edges[:, 1]
length = np.linalg.norm(poses[i, :2] - poses[j, :2], axis=1)
false = ~chain & (length > NEAR_MISS_M)
print(f"{(~chain).sum()} non-chain edges, {false.sum()} false (> {NEAR_MISS_M} m apart)")
if false.any():
    q = np.percentile(length[false], [0, 25, 50, 75, 100])
    print("false edges' length (m): min {:.2f}, quartiles {:.2f} / {:.2f} / {:.2f}, max {:.2f}".format(*q))
    cells = collections.Counter()
    for a, b in zip(np.floor(poses[i[false], :2]).astype(int), np.floor(poses[j[false], :2]).astype(int)):
        cells[tuple(sorted((tuple(a), tuple(b))))] += 1
    print(f"most joined pairs of 1 m cells (x, y of the lower-left corner), of {len(cells)}:")
    for (a, b), n in cells.most_common(args.top):
        print(f"  ({a[0]:3d}, {a[1]:3d}) - ({b[0]:3d}, {b[1]:3d}): {n} edge(s), "
              f"{np.hypot(a[0] - b[0], a[1] - b[1]):.1f} m apart")
    pair = np.sort(np.stack([trajectory[i], trajectory[j]], axis=1), axis=1)
    true = ~chain & (length <= TRUE_M)
    print(f"{(trajectory[i[false]] == trajectory[j[false]]).sum()} false edge(s) within one trajectory; "
          "pairs of trajectories holding the most:")
    held = collections.Counter(map(tuple, pair[false]))
    for (a, b), n in held.most_common(args.top):
        same = (pair[:, 0] == a) & (pair[:, 1] == b)
        print(f"  trajectories {a} and {b}: {n} false, {int((same & true).sum())} true closure(s) between them")
