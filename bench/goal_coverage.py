#!/usr/bin/python3
"""How well a dataset covers the goals of navigation episodes, and how O4A fares by coverage.

    /usr/bin/python3 bench/goal_coverage.py DATA.h5 MAP.yaml|MAP_NAME EPISODES.jsonl [EPISODES.jsonl ...] [--method NAME] [--bin NAME]

For every episode's goal pose it counts the dataset frames within 0.5 m and 30 degrees (the
views h has seen of that place, looking that way) and the goal's clearance from the walls, then
prints, by coverage and by clearance, the share of goals and the success rate the log records
for one method (o4a unless --method names another), over every bin unless --bin names one.
The success rates mean something only for a log of a bundle trained on DATA.h5; the coverage
columns hold for any log with the same episodes (same map, seed and episodes per bin).
Reads ground-truth poses, so it belongs to the analysis side, never to learn/.
"""
import json
import sys

import numpy as np
from collected_data import one_environment
from map_grid import read_grid

RADIUS_M, HEADING_DEG = 0.5, 30.0


def read_map(yaml_path):
    """Occupied cells' centres (world metres) of a map_server map, trinary PGM."""
    image, res, origin = read_grid(yaml_path)
    rows, cols = np.nonzero(image < 100)
    return np.stack([origin[0] + (cols + 0.5) * res, origin[1] + (image.shape[0] - 1 - rows + 0.5) * res], axis=1)


def main(argv):
    def option(name, default):
        nonlocal argv
        if name not in argv:
            return default
        k = argv.index(name)
        value = argv[k + 1]
        argv = argv[:k] + argv[k + 2:]
        return value

    method, only_bin = option("--method", "o4a"), option("--bin", None)
    if len(argv) < 4:
        sys.exit(__doc__)
    data, map_yaml, logs = argv[1], argv[2], argv[3:]
    with one_environment(data) as env:
        poses = env["gt/pose"][:]
    walls = read_map(map_yaml)
    episodes = [e for path in logs for e in map(json.loads, open(path))
                if e["method"] == method and only_bin in (None, e["bin"])]
    if not episodes:
        sys.exit(f"no {method} episodes{'' if only_bin is None else ' in bin ' + only_bin} in " + ", ".join(logs))
    counts, clearance, success, very_hard = [], [], [], []
    for e in episodes:
        gx, gy, gt = e["goal"]
        near = np.hypot(poses[:, 0] - gx, poses[:, 1] - gy) < RADIUS_M
        facing = np.abs((poses[:, 2] - gt + np.pi) % (2 * np.pi) - np.pi) < np.radians(HEADING_DEG)
        counts.append(int((near & facing).sum()))
        clearance.append(float(np.sqrt(((walls - [gx, gy]) ** 2).sum(axis=1).min())))
        success.append(e["success"])
        very_hard.append(e["bin"] == "very_hard")
    counts, clearance, success, very_hard = map(np.array, (counts, clearance, success, very_hard))
    print(f"{data}: {len(poses)} frames; {len(episodes)} {method} goals from {', '.join(logs)}")
    print(f"frames within {RADIUS_M} m and {HEADING_DEG:.0f} deg of a goal: median {np.median(counts):.0f}, "
          f"goals with none {np.mean(counts == 0):.3f}, with fewer than 10 {np.mean(counts < 10):.3f}")

    def row(label, m):
        vh = m & very_hard
        sr = f"{success[m].mean():.2f}" if m.any() else "-"
        vh_sr = f"{success[vh].mean():.2f}" if vh.any() else "-"
        print(f"| {label} | {m.mean():.3f} | {sr} | {vh.sum()} | {vh_sr} |")

    print("\n| goal coverage (frames) | share of goals | SR | very hard goals | very hard SR |\n|---|---:|---:|---:|---:|")
    for lo, hi in [(0, 0), (1, 3), (4, 9), (10, 19), (20, None)]:
        row(f"{lo}" if lo == hi else f"{lo}+" if hi is None else f"{lo}-{hi}",
            (counts >= lo) & (counts <= (hi if hi is not None else counts.max())))
    print("\n| goal clearance (m) | share of goals | SR | very hard goals | very hard SR |\n|---|---:|---:|---:|---:|")
    for lo, hi in [(0, 0.3), (0.3, 0.5), (0.5, 1.0), (1.0, np.inf)]:
        row(f"{lo}-{hi}", (clearance >= lo) & (clearance < hi))


if __name__ == "__main__":
    main(sys.argv)
