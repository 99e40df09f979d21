#!/usr/bin/python3
"""Isomap and alpha persistence: o4a against scikit-learn and GUDHI, in one run, on the
shared floor-plan point sets (a 20 m x 10 m floor with two holes, lifted to 10-D).

usage: analysis_vs_peers.py BUILD_DIR OUTDIR [--quick]
Prints one JSON line per measurement and a summary table. Timings are wall-clock medians
of REPEATS runs (1 for the slow peers); peak memory is the child's max RSS (/usr/bin/time).
"""
import json
import os
import re
import statistics
import subprocess
import sys
import time

import numpy as np
from scipy.spatial import procrustes

BUILD, OUT = sys.argv[1], sys.argv[2]
QUICK = "--quick" in sys.argv
O4A = os.path.join(BUILD, "o4a")
HERE = os.path.dirname(os.path.abspath(__file__))
os.makedirs(OUT, exist_ok=True)


def timed(cmd):
    """Runs cmd under /usr/bin/time -v: (seconds, max RSS in MB)."""
    start = time.perf_counter()
    res = subprocess.run(["/usr/bin/time", "-v"] + cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    seconds = time.perf_counter() - start
    if res.returncode != 0:
        raise SystemExit(f"failed: {' '.join(cmd)}\n{res.stderr[-2000:]}")
    rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", res.stderr).group(1)) / 1024
    return seconds, rss


def report(**kw):
    print(json.dumps(kw), flush=True)
    return kw


def points(n, dims):
    return os.path.join(OUT, f"floor_N{n}_{dims}d.npy")


sizes = [2000, 10000] if QUICK else [2000, 10000, 100000, 240000, 1000000]
subprocess.run([os.path.join(BUILD, "bench", "o4a_make_floorplan"), OUT] + [str(n) for n in sizes], check=True)

SKLEARN_PEER = """
import sys, time, numpy as np
from sklearn.manifold import Isomap
x = np.load(sys.argv[1]); y = Isomap(n_neighbors=10, n_components=2).fit_transform(x); np.save(sys.argv[2], y)
"""
GUDHI_PEER = """
import sys, numpy as np, gudhi
p = np.load(sys.argv[1]); st = gudhi.AlphaComplex(points=p).create_simplex_tree(); st.persistence()
"""
rows = []
# Isomap on the 10-D lift: quality at 2,000 (full Isomap both sides), speed at 10,000.
for n in [2000, 10000]:
    ours_csv = os.path.join(OUT, f"ours_{n}.csv")
    ours = [timed([O4A, "isomap", "--points", points(n, 10), "--k", "10", "--out", ours_csv]) for _ in range(3)]
    peer_npy = os.path.join(OUT, f"sklearn_{n}.npy")
    peer = timed(["/usr/bin/python3", "-c", SKLEARN_PEER, points(n, 10), peer_npy])
    truth = np.load(points(n, 2))
    y_ours = np.loadtxt(ours_csv, delimiter=",")
    y_peer = np.load(peer_npy)
    row = {"what": "isomap_10d", "n": n, "o4a_s": statistics.median(t for t, _ in ours),
           "o4a_rss_mb": max(m for _, m in ours), "sklearn_s": peer[0], "sklearn_rss_mb": peer[1],
           "o4a_disparity": procrustes(truth, y_ours)[2], "sklearn_disparity": procrustes(truth, y_peer)[2]}
    if n == 2000:
        from sklearn.manifold import trustworthiness
        x = np.load(points(n, 10))
        row["o4a_trustworthiness"] = trustworthiness(x, y_ours, n_neighbors=10)
        row["sklearn_trustworthiness"] = trustworthiness(x, y_peer, n_neighbors=10)
    row["speedup"] = row["sklearn_s"] / row["o4a_s"]
    rows.append(report(**row))
# Isomap where scikit-learn cannot go (its N x N matrix): 2-D points, landmarks.
for n in [s for s in sizes if s >= 100000 and s <= 240000]:
    ours_csv = os.path.join(OUT, f"ours_{n}.csv")
    t, rss = timed([O4A, "isomap", "--points", points(n, 2), "--k", "10", "--out", ours_csv])
    truth = np.load(points(n, 2))
    y = np.loadtxt(ours_csv, delimiter=",")
    rows.append(report(what="isomap_2d_landmarks", n=n, o4a_s=t, o4a_rss_mb=rss, o4a_disparity=procrustes(truth, y)[2]))
# Alpha persistence on the 2-D points against GUDHI.
for n in [s for s in sizes if s >= 10000 and s != 240000]:
    bars = os.path.join(OUT, f"bars_{n}.csv")
    reps = 3 if n <= 100000 else 1
    ours = [timed([O4A, "persistence", "--points", points(n, 2), "--out", bars]) for _ in range(reps)]
    peer = [timed(["/usr/bin/python3", "-c", GUDHI_PEER, points(n, 2)]) for _ in range(reps)]
    o, p = statistics.median(t for t, _ in ours), statistics.median(t for t, _ in peer)
    rows.append(report(what="alpha_persistence_2d", n=n, o4a_s=o, o4a_rss_mb=max(m for _, m in ours), gudhi_s=p,
                       gudhi_rss_mb=max(m for _, m in peer), speedup=p / o))

print("\n| measurement | N | o4a | peer | ratio |\n|---|---:|---:|---:|---:|")
for r in rows:
    peer = r.get("sklearn_s", r.get("gudhi_s"))
    name = {"isomap_10d": "Isomap (10-D, k=10) vs scikit-learn", "isomap_2d_landmarks": "landmark Isomap (2-D)",
            "alpha_persistence_2d": "alpha persistence vs GUDHI"}[r["what"]]
    print(f"| {name} | {r['n']:,} | {r['o4a_s']:.2f} s, {r['o4a_rss_mb']:.0f} MB | "
          + (f"{peer:.2f} s | {peer / r['o4a_s']:.1f}x |" if peer else "- | - |"))
