#!/usr/bin/python3
"""Which trajectory registrations of a learned graph are wrong, by the dataset's ground-truth poses.

A pair of trajectories counts as registered when the graph holds loop closures between them (the
graph keeps only the closures its registration agrees with), and as wrong when the median distance
between the two frames of those closures is over 0.75 m (the near-miss bound of
bench/without_false_edges.py). With --unchecked, the registrations that graph has and this one does
not are the ones a check dropped: how many of them were wrong and how many true.

usage: wrong_registrations.py GRAPH.h5 DATA.h5 [--unchecked UNCHECKED_GRAPH.h5]   (one environment)
"""
import argparse
import collections

import h5py
import numpy as np
from collected_data import one_environment

NEAR_MISS_M = 0.75

parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
parser.add_argument("graph")
parser.add_argument("data")
parser.add_argument("--unchecked")
args = parser.parse_args()
with one_environment(args.data) as env:
    poses, starts, lengths = env["gt/pose"][:], env["traj_start"][:], env["traj_length"][:]
trajectory = np.repeat(np.arange(len(starts)), lengths)


def registrations(path):
    """(A, B) -> (closures, wrong) for every pair of trajectories the graph closes between."""
    with h5py.File(path, "r") as g:
        edges, chain = g["edges"][:], g["chain"][:].astype(bool)
    if edges.max(initial=0) >= len(poses):
        raise SystemExit(f"{path} has nodes beyond the {len(poses)} frames of {args.data}")
    i, j = edges[~chain, 0], edges[~chain, 1]
    across = trajectory[i] != trajectory[j]
    i, j = i[across], j[across]
    distance = np.linalg.norm(poses[i, :2] - poses[j, :2], axis=1)
    by_pair = collections.defaultdict(list)
    for a, b, d in zip(np.minimum(trajectory[i], trajectory[j]), np.maximum(trajectory[i], trajectory[j]), distance):
        by_pair[(a, b)].append(d)
    return {pair: (len(d), np.median(d) > NEAR_MISS_M) for pair, d in by_pair.items()}


kept = registrations(args.graph)
wrong = [p for p, (_, w) in kept.items() if w]
print(f"{args.graph}: {len(kept)} registrations, {len(wrong)} wrong, holding "
      f"{sum(kept[p][0] for p in wrong)} closures")
for pair in sorted(wrong, key=lambda p: -kept[p][0])[:10]:
    print(f"  trajectories {pair[0]} and {pair[1]}: {kept[pair][0]} closures")
if args.unchecked:
    unchecked = registrations(args.unchecked)
    dropped = [p for p in unchecked if p not in kept]
    dropped_wrong = sum(unchecked[p][1] for p in dropped)
    print(f"against {args.unchecked} ({len(unchecked)} registrations, "
          f"{sum(w for _, w in unchecked.values())} wrong): {len(dropped)} dropped, {dropped_wrong} wrong and "
          f"{len(dropped) - dropped_wrong} true")
