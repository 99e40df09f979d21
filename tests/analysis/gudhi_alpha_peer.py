#!/usr/bin/python3
"""Peer for the persistence cross-check: GUDHI's alpha-complex persistence of 2-D points.

usage: gudhi_alpha_peer.py POINTS.npy OUT.csv
Writes one bar a line, "dim,birth,death", in alpha radius units (GUDHI filters by squared
radius: the square roots are taken here); death "inf" for the essential class.
"""
import math
import sys
import time

import gudhi
import numpy as np

points = np.load(sys.argv[1])
start = time.perf_counter()
tree = gudhi.AlphaComplex(points=points).create_simplex_tree()
bars = tree.persistence()
seconds = time.perf_counter() - start
with open(sys.argv[2], "w") as f:
    for dim, (birth, death) in bars:
        d = "inf" if math.isinf(death) else repr(math.sqrt(max(death, 0.0)))
        f.write(f"{dim},{math.sqrt(max(birth, 0.0))!r},{d}\n")
print(f"gudhi: {len(bars)} bars in {seconds:.3f} s")
