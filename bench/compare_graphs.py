#!/usr/bin/python3
"""Fraction of one graph's edges (the exhaustive mode's) that another (the radius mode's) has.

usage: compare_graphs.py EXHAUSTIVE.h5 RADIUS.h5
"""
import sys

import h5py
import numpy as np


def edge_set(path):
    with h5py.File(path, "r") as f:
        e = f["edges"][:].astype(np.int64)
        n = int(f.attrs["num_nodes"])
    return set((e[:, 0] * n + e[:, 1]).tolist())


full, fast = edge_set(sys.argv[1]), edge_set(sys.argv[2])
print(f"exhaustive edges {len(full)}, radius edges {len(fast)}, recall {len(full & fast) / max(1, len(full)):.4f}")
