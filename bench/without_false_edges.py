#!/usr/bin/python3
"""A learned graph.h5 without its spurious edges (wormholes included), by the dataset's ground-truth
poses: kept are the chain edges, true closures (<= 0.30 m and 17 deg apart, the audit's 0.25 m / 15 deg
plus its tolerance) and near misses (<= 0.75 m and 45 deg). A diagnostic of what the false edges cost
(p+ trained on it, `bench/graph_step_agreement.py` on it); never part of o4a's pipeline.

With --chain-only, only the chain edges are kept (f trained on observed steps alone).

usage: without_false_edges.py LEARNED_GRAPH.h5 DATA.h5 OUT.h5 [--chain-only]   (one environment)
"""
import sys

import h5py
import numpy as np
from collected_data import one_environment

learned, data, out = sys.argv[1:4]
with one_environment(data) as env:
    poses = env["gt/pose"][:]
with h5py.File(learned, "r") as g, h5py.File(out, "w") as o:
    edges, chain = g["edges"][:], g["chain"][:].astype(bool)
    i, j = edges[:, 0], edges[:, 1]
    distance = np.linalg.norm(poses[i, :2] - poses[j, :2], axis=1)
    turn = np.abs((poses[i, 2] - poses[j, 2] + np.pi) % (2 * np.pi) - np.pi)
    keep = chain.copy() if "--chain-only" in sys.argv else chain | ((distance <= 0.75) & (turn <= np.radians(45)))
    for k, v in g.attrs.items():
        o.attrs[k] = v
    for name in ("edges", "chain", "action", "weight"):
        o[name] = g[name][:][keep]
print(f"{keep.sum()} of {len(keep)} edges kept -> {out}")
