#!/usr/bin/python3
"""A graph.h5 with its loop closures changed, to train p+ on (`o4a train geodesic --graph OUT`):
--floor W raises every closure's weight to at least W; --scale K multiplies closure weights by K;
--keep A[,A...] keeps only the closures whose action id (0 STOP, 1 FORWARD, 2 LEFT, 3 RIGHT) is listed.
Chain edges are kept as they are.

usage: closure_variants.py GRAPH.h5 OUT.h5 (--floor W | --scale K | --keep A[,A...])
"""
import sys

import h5py
import numpy as np

src, out, mode, value = sys.argv[1:5]
with h5py.File(src, "r") as g, h5py.File(out, "w") as o:
    for k, v in g.attrs.items():
        o.attrs[k] = v
    chain, weight, action = g["chain"][:].astype(bool), g["weight"][:].astype(np.float32), g["action"][:]
    keep = np.ones(len(chain), bool)
    if mode == "--floor":
        weight[~chain] = np.maximum(weight[~chain], float(value))
    elif mode == "--scale":
        weight[~chain] *= float(value)
    elif mode == "--keep":
        keep = chain | np.isin(action, [int(a) for a in value.split(",")])
    else:
        sys.exit(f"unknown option {mode}: --floor, --scale or --keep")
    for k in g.keys():
        o[k] = (weight if k == "weight" else g[k][:])[keep]
    print(f"{keep.sum()} of {len(keep)} edges ({(keep & ~chain).sum()} closures) -> {out}")
