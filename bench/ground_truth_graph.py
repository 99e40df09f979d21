#!/usr/bin/python3
"""The graph a perfect f† would build: a graph.h5's chain edges plus every ordered pair of frames
within 0.25 m and 15 degrees by the dataset's ground-truth poses, 2.0 per edge (one learned step).
`o4a audit graph` on it gives the ceiling of the shortest-path Spearman for that dataset.

usage: ground_truth_graph.py LEARNED_GRAPH.h5 DATA.h5 OUT.h5   (one environment)
"""
import sys

import h5py
import numpy as np
from scipy.spatial import cKDTree

learned, data, out = sys.argv[1:4]
with h5py.File(learned, "r") as g:
    chain = g["chain"][:].astype(bool)
    chain_edges, chain_actions = g["edges"][:][chain], g["action"][:][chain]
    attrs = dict(g.attrs)
with h5py.File(data, "r") as d:
    envs = list(d["envs"].keys())
    if len(envs) != 1:
        sys.exit(f"{data}: {len(envs)} environments, this script handles one")
    pose = d["envs"][envs[0]]["gt/pose"][:]

pairs = cKDTree(pose[:, :2]).query_pairs(0.25, output_type="ndarray")
turn = np.abs((pose[pairs[:, 0], 2] - pose[pairs[:, 1], 2] + np.pi) % (2 * np.pi) - np.pi)
pairs = pairs[turn <= np.radians(15)]
closures = np.concatenate([pairs, pairs[:, ::-1]])
with h5py.File(out, "w") as o:
    for k, v in attrs.items():
        o.attrs[k] = v
    o["edges"] = np.concatenate([chain_edges, closures]).astype(np.int32)
    o["chain"] = np.concatenate([np.ones(len(chain_edges)), np.zeros(len(closures))]).astype(np.int8)
    o["action"] = np.concatenate([chain_actions, np.zeros(len(closures))]).astype(np.int8)
    o["weight"] = np.full(len(chain_edges) + len(closures), 2.0, np.float32)
print(f"{len(chain_edges)} chain edges, {len(closures)} ground-truth closures -> {out}")
