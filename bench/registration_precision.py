#!/usr/bin/python3
"""How precisely the embedding localises, and how precisely two trajectories can be registered,
by the ground-truth poses (the simulator's dead reckoning is exact, so a registration's error is
that of its implied starts). Registration as learn/src/registration.cc does it: the mode of the
implied starts within 0.3 m / 10 degrees (>= 20 agreeing, up to 256 tried), then their mean;
correspondences either the graph's cross-trajectory closures with f†'s action, or each frame's
nearest frame (in d_h, below R) of another trajectory taken as the same pose.

usage: registration_precision.py EMBEDDINGS.h5 DATA.h5 GRAPH.h5 [HELD_EMBEDDINGS.h5 HELD_DATA.h5]
"""
import sys
from collections import defaultdict

import h5py
import numpy as np
from collected_data import one_environment
from scipy.spatial import cKDTree


def wrap(a):
    return (a + np.pi) % (2 * np.pi) - np.pi


def compose(a, b):
    c, s = np.cos(a[..., 2]), np.sin(a[..., 2])
    return np.stack([a[..., 0] + c * b[..., 0] - s * b[..., 1], a[..., 1] + s * b[..., 0] + c * b[..., 1],
                     wrap(a[..., 2] + b[..., 2])], -1)


def inverse(a):
    c, s = np.cos(a[..., 2]), np.sin(a[..., 2])
    return np.stack([-(c * a[..., 0] + s * a[..., 1]), s * a[..., 0] - c * a[..., 1], -a[..., 2]], -1)


def load(emb, data):
    with one_environment(data) as g:
        pose, start, length = g["gt/pose"][:], g["traj_start"][:], g["traj_length"][:]
    x = h5py.File(emb, "r")["embeddings"][:]
    if len(x) != len(pose):
        sys.exit(f"{emb} has {len(x)} rows, {data} {len(pose)} frames")
    traj = np.repeat(np.arange(len(start)), length)
    return x, pose, start, traj


x, pose, start, traj = load(sys.argv[1], sys.argv[2])
local = compose(inverse(pose[start[traj]]), pose)  # each frame in its trajectory's first frame


def register(pairs, motions, label):
    groups = defaultdict(list)
    for k, (i, j) in enumerate(pairs):
        groups[tuple(sorted((traj[i], traj[j])))].append(k)
    errors, support = [], []
    for (a, b), ks in groups.items():
        if len(ks) < 20:
            continue
        ks = np.array(ks)
        i, j = pairs[ks, 0], pairs[ks, 1]
        implied = compose(compose(local[i], motions[ks]), inverse(local[j]))  # j's start in i's start frame
        flip = traj[i] != a
        implied[flip] = inverse(implied[flip])
        agree = [(np.hypot(*(implied[:, :2] - implied[c, :2]).T) < 0.3) &
                 (np.abs(wrap(implied[:, 2] - implied[c, 2])) < np.radians(10))
                 for c in range(0, len(ks), max(1, len(ks) // 256))]
        best = max(agree, key=np.sum)
        if best.sum() < 20:
            continue
        m = implied[best]
        est = np.array([m[:, 0].mean(), m[:, 1].mean(), np.arctan2(np.sin(m[:, 2]).mean(), np.cos(m[:, 2]).mean())])
        true = compose(inverse(pose[start[a]]), pose[start[b]])
        frames_b = np.where(traj[i] == b, i, j)
        err = np.hypot(*(compose(est[None], local[frames_b])[:, :2] - compose(true[None], local[frames_b])[:, :2]).T)
        errors.append((np.median(err), np.degrees(abs(wrap(est[2] - true[2])))))
        support.append(best.sum())
    e = np.array(errors)
    print(f"{label}: {len(e)} of {len(start) * (len(start) - 1) // 2} trajectory pairs registered (support median "
          f"{np.median(support):.0f}); error median {np.median(e[:, 0]):.3f} m, {np.median(e[:, 1]):.2f} deg (p90 "
          f"{np.percentile(e[:, 0], 90):.3f} m, {np.percentile(e[:, 1], 90):.2f} deg); off by > 0.3 m: {np.mean(e[:, 0] > 0.3):.3f}")


with h5py.File(sys.argv[3], "r") as g:
    closure = ~g["chain"][:].astype(bool)
    edges, action = g["edges"][:][closure], g["action"][:][closure]
cross = traj[edges[:, 0]] != traj[edges[:, 1]]
motion_of = np.array([[0, 0, 0], [0.25, 0, 0], [0, 0, np.radians(15)], [0, 0, -np.radians(15)]])
register(edges[cross], motion_of[action[cross]], "through the graph's closures")

dist, nn = cKDTree(x).query(x, k=60)
for radius, each in [(3.25, False), (2.0, True)]:
    pairs = []
    for i in range(len(x)):
        seen = set()
        for dd, j in zip(dist[i], nn[i]):
            if traj[j] != traj[i] and dd < radius and traj[j] not in seen:
                seen.add(traj[j])
                pairs.append((i, j))
                if not each:
                    break
    pairs = np.array(pairs)
    register(pairs, np.zeros((len(pairs), 3)),
             f"nearest frame of {'every other trajectory' if each else 'another trajectory'} within d_h {radius}")

if len(sys.argv) > 5:  # localisation: a held-out view's nearest training frame in d_h
    hx, hpose, _, _ = load(sys.argv[4], sys.argv[5])
    d, idx = cKDTree(x).query(hx, k=1)
    dp = np.hypot(*(pose[idx, :2] - hpose[:, :2]).T)
    da = np.degrees(np.abs(wrap(pose[idx, 2] - hpose[:, 2])))
    print(f"localisation of {len(hx)} held-out views: nearest training frame {np.median(dp):.2f} m, {np.median(da):.1f} "
          f"deg away (median; p90 {np.percentile(dp, 90):.2f} m, {np.percentile(da, 90):.1f} deg)")
