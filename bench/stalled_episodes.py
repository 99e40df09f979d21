#!/usr/bin/python3
"""Where a method's failed episodes stall: for each, how many distinct positions its last 200 steps
visit (2: it cycles between two places), and the 1 m squares (rounded x, y) where they end.

    /usr/bin/python3 bench/stalled_episodes.py EPISODES.jsonl [--method NAME]

Needs a traced log (`o4a navigate eval` without --no-trace), which holds every episode's poses.
"""
import collections
import json
import sys


def main(argv):
    method = argv[argv.index("--method") + 1] if "--method" in argv else "oracle"
    if len(argv) < 2:
        sys.exit(__doc__)
    failed = [e for e in map(json.loads, open(argv[1])) if e["method"] == method and not e["success"]]
    if failed and not failed[0]["poses"]:
        sys.exit(f"{argv[1]}: no poses in the log (run the evaluation without --no-trace)")
    places = collections.Counter(len({(round(x, 2), round(y, 2)) for x, y, _ in e["poses"][-200:]}) for e in failed)
    ends = collections.Counter((round(e["poses"][-1][0]), round(e["poses"][-1][1])) for e in failed)
    print(f"{len(failed)} failed {method} episodes; distinct positions in their last 200 steps: "
          + ", ".join(f"{k}: {v} episode(s)" for k, v in sorted(places.items())))
    print("where they end (1 m squares around x, y): " + ", ".join(f"{k}: {v}" for k, v in ends.most_common(8)))


if __name__ == "__main__":
    main(sys.argv)
