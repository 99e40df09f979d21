#!/usr/bin/python3
"""Peer for the Isomap cross-check: scikit-learn's Isomap on the same points.

usage: sklearn_isomap_peer.py POINTS.npy TRUTH_2D.npy K OUT.json
Writes {"disparity", "trustworthiness", "seconds"}: SciPy's Procrustes disparity against the
true 2-D coordinates and scikit-learn's trustworthiness (k = 10) of the 2-D embedding.
"""
import json
import sys
import time

import numpy as np
from scipy.spatial import procrustes
from sklearn.manifold import Isomap, trustworthiness

points = np.load(sys.argv[1])
truth = np.load(sys.argv[2])
k = int(sys.argv[3])
start = time.perf_counter()
y = Isomap(n_neighbors=k, n_components=2).fit_transform(points)
seconds = time.perf_counter() - start
_, _, disparity = procrustes(truth, y)
result = {
    "disparity": float(disparity),
    "trustworthiness": float(trustworthiness(points, y, n_neighbors=10)),
    "seconds": seconds,
}
with open(sys.argv[4], "w") as f:
    json.dump(result, f)
print(json.dumps(result))
