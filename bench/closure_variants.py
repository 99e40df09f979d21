#!/usr/bin/python3
"""A graph.h5 with its loop closures changed, to train p+ on (`o4a train geodesic --graph OUT`):
--floor W raises every closure's weight to at least W; --scale K multiplies closure weights by K;
--scale-motion K multiplies only the weights of closures f† names a motion for (FORWARD, LEFT, RIGHT) by K;
--max-weight W keeps only the closures of weight (d_h) at most W;
--keep A[,A...] keeps only the closures whose action id (0 STOP, 1 FORWARD, 2 LEFT, 3 RIGHT) is listed;
--support K,T keeps a closure (i, j) only when closures join i + d to j + d + e (same direction of travel) or to
j - d + e (opposite), |e| <= 1, for at least T of the offsets d in +-1..K, both frames staying in their
trajectories (sequence consistency, SeqSLAM-like; trajectories are the runs of chain edges).
Chain edges are kept as they are.

usage: closure_variants.py GRAPH.h5 OUT.h5 (--floor W | --scale K | --scale-motion K | --max-weight W | --keep A[,A...] | --support K,T
       | --nms G | --mutual-nms G)
"""
import sys

import h5py
import numpy as np


def trajectories(edges, chain):
    """Each frame's trajectory id: a frame with no chain edge into it starts one."""
    starts = np.ones(int(edges.max()) + 1, bool)
    starts[edges[chain, 1]] = False
    return np.cumsum(starts)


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
    elif mode == "--scale-motion":
        weight[~chain & (action != 0)] *= float(value)
    elif mode == "--max-weight":
        keep = chain | (weight <= float(value))
    elif mode == "--keep":
        keep = chain | np.isin(action, [int(a) for a in value.split(",")])
    elif mode in ("--nms", "--mutual-nms"):
        gap = int(value)
        edges = g["edges"][:].astype(np.int64)
        trajectory = trajectories(edges, chain)
        closure_ids = np.flatnonzero(~chain)

        def suppressed(frm, to):
            """Closures that are the least-d_h one of their (frm, action, pass of to's trajectory)."""
            f, t = edges[closure_ids, frm], edges[closure_ids, to]
            a, w = action[closure_ids], weight[closure_ids]
            order = np.lexsort((t, trajectory[t], a, f))
            f, t, a, w = f[order], t[order], a[order], w[order]
            new_run = np.ones(len(order), bool)
            new_run[1:] = (f[1:] != f[:-1]) | (a[1:] != a[:-1]) | (trajectory[t[1:]] != trajectory[t[:-1]]) | (
                t[1:] - t[:-1] > gap)
            run = np.cumsum(new_run)
            best = np.lexsort((w, run))  # by run, least weight first
            first = np.ones(len(best), bool)
            first[1:] = run[best[1:]] != run[best[:-1]]
            kept = np.zeros(len(chain), bool)
            kept[closure_ids[order[best[first]]]] = True
            return kept

        kept = suppressed(0, 1)
        if mode == "--mutual-nms":
            kept &= suppressed(1, 0)
        keep = chain | kept
    elif mode == "--support":
        window, needed = (int(v) for v in value.split(","))
        edges = g["edges"][:].astype(np.int64)
        n = int(edges.max()) + 1
        trajectory = trajectories(edges, chain)
        closures = edges[~chain]
        keys = np.sort(closures[:, 0] * n + closures[:, 1])

        def joined(a, b, i, j):
            ok = (a >= 0) & (a < n) & (b >= 0) & (b < n)
            a, b = np.where(ok, a, 0), np.where(ok, b, 0)
            ok &= (trajectory[a] == trajectory[i]) & (trajectory[b] == trajectory[j])
            at = np.clip(np.searchsorted(keys, a * n + b), 0, len(keys) - 1)
            return ok & (keys[at] == a * n + b)

        i, j = closures[:, 0], closures[:, 1]
        same, opposite = np.zeros(len(i), int), np.zeros(len(i), int)
        for d in [s * k for k in range(1, window + 1) for s in (1, -1)]:
            same += np.logical_or.reduce([joined(i + d, j + d + e, i, j) for e in (-1, 0, 1)])
            opposite += np.logical_or.reduce([joined(i + d, j - d + e, i, j) for e in (-1, 0, 1)])
        keep[~chain] = np.maximum(same, opposite) >= needed
    else:
        sys.exit(f"unknown option {mode}: --floor, --scale, --scale-motion, --max-weight, --keep, --support, --nms or --mutual-nms")
    for k in g.keys():
        o[k] = (weight if k == "weight" else g[k][:])[keep]
    print(f"{keep.sum()} of {len(keep)} edges ({(keep & ~chain).sum()} closures) -> {out}")
