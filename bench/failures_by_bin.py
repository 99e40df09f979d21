#!/usr/bin/python3
"""How a method's episodes fail, bin by bin and over all bins, from an episode log (traced or not): the
median geodesic to the goal at the start, the failures by status (reached = a STOP too far, timeout =
out of steps) and by kind (goal_boxes.py: a STOP within 2 m, a STOP farther, the goal passed within 1 m
without a STOP, lost), and the failures' median final distance to the goal and path length.

    /usr/bin/python3 bench/failures_by_bin.py EPISODES.jsonl [--method NAME]   (default o4a)
"""
import collections
import json
import statistics
import sys

from goal_boxes import kind_counts


def main(argv):
    if len(argv) < 2:
        sys.exit(__doc__)
    method = argv[argv.index("--method") + 1] if "--method" in argv else "o4a"
    episodes = [e for e in map(json.loads, open(argv[1])) if e["method"] == method]
    if not episodes:
        sys.exit(f"{argv[1]}: no episodes of method {method}")
    for b in ["easy", "medium", "hard", "very_hard", "all"]:
        es = [e for e in episodes if b in (e["bin"], "all")]
        if not es:
            continue
        failed = [e for e in es if not e["success"]]
        line = f"{b}: {len(es)} episodes, d0 median {statistics.median(e['d0'] for e in es):.1f} m, {len(failed)} failed"
        if failed:
            status = collections.Counter(e["status"] for e in failed)
            line += (" (" + ", ".join(f"{k} {v}" for k, v in sorted(status.items())) + ")"
                     f", final DTG median {statistics.median(e['dtg'] for e in failed):.1f} m"
                     f", path median {statistics.median(e['path_length'] for e in failed):.1f} m"
                     f"; {kind_counts(failed)}")
        print(line)


if __name__ == "__main__":
    main(sys.argv)
