#!/usr/bin/env bash
# The generalisation sweep's machinery on configs/tiny.yaml (meaningless numbers, seconds a map):
# two maps as two independent jobs, a resumed job that redoes nothing, and the merged report.
set -euo pipefail
BUILD=$1
OUT=$2
SRC=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$OUT" && mkdir -p "$OUT"
fail() { echo "FAIL: $*" >&2; exit 1; }
export CONFIG=$SRC/configs/tiny.yaml SEEDS=1000 EPISODES=2
"$SRC/bench/generalisation.sh" "$BUILD" "random:seed=1000,area=80" "$OUT/a" > "$OUT/a.log" 2>&1 || fail "job a: $(tail -3 "$OUT/a.log")"
"$SRC/bench/generalisation.sh" "$BUILD" "random:seed=1002,area=110,loops=no" "$OUT/b" > "$OUT/b.log" 2>&1 ||
  fail "job b: $(tail -3 "$OUT/b.log")"
"$SRC/bench/generalisation.sh" "$BUILD" "random:seed=1000,area=80" "$OUT/a" > "$OUT/a2.log" 2>&1 || fail "rerun of job a"
grep -q "collect\|train all\|navigate eval" "$OUT/a2.log" && fail "the rerun redid a step: $(cat "$OUT/a2.log")"
/usr/bin/python3 "$SRC/bench/generalisation_merge.py" "$OUT"/*/result.json --out "$OUT/report" > /dev/null ||
  fail "merge"
/usr/bin/python3 - "$OUT/report/sweep.json" <<'PY' || fail "merged report"
import json, sys
r = json.load(open(sys.argv[1]))
s = r["summary"]
assert s["maps"] == 2 and len(r["maps"]) == 2, s
assert s["worst_map"] in {m["map"] for m in r["maps"]}, s
for m in r["maps"]:
    assert m["frames"] == 480 and m["navigable_m2"] > 60 and m["cpu_minutes"] > 0, m
    assert set(m["baselines"]) == {"ving_oracle", "random"}, m["baselines"].keys()
    assert 0 <= m["o4a"]["overall"]["sr"] <= 1
PY
echo "sweep ok"
