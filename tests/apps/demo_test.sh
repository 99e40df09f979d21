#!/usr/bin/env bash
# End-to-end test of `o4a demo --quick` (the stages of `./run demo`, small): every report and
# figure index.md links to exists, index.md's reading quotes the reports' own numbers, and a
# second run resumes from what the first wrote.
set -euo pipefail
O4A=$1
OUT=$2
rm -rf "$OUT" && mkdir -p "$OUT"
fail() { echo "FAIL: $*" >&2; exit 1; }

"$O4A" demo --quick --threads 1 --out "$OUT/demo" > "$OUT/first.txt" 2> "$OUT/first.err" || {
  tail -20 "$OUT/first.err" >&2; fail "o4a demo --quick failed"; }
grep -q "^summary (" "$OUT/first.txt" || fail "no summary printed"

/usr/bin/python3 - "$OUT/demo" <<'PY'
import json, os, re, sys
out = sys.argv[1]
md = open(os.path.join(out, "index.md")).read()
# Every linked file exists.
for link in re.findall(r"\]\(([^)]+)\)", md):
    assert os.path.isfile(os.path.join(out, link)), f"index.md links to missing {link}"
audit = json.load(open(os.path.join(out, "audit/graph_audit.json")))
topo = json.load(open(os.path.join(out, "topology/topology_report.json")))
nav = json.load(open(os.path.join(out, "navigation/navigation_report.json")))
reading = md.split("\n\n")[1]
precision = audit["loop_closures"]["precision"]
assert f"precision {precision:.2g}" in reading, (precision, reading)
t = topo["isomap_verdict"]["topology"]
holes = f"{t['matched_obstacles']:.3g} of the map's {t['expected_b1']:.3g} holes found among {t['found_b1']:.3g} lasting hole(s)"
assert holes in reading, (holes, reading)
assert t["matched_obstacles"] <= min(t["expected_b1"], t["found_b1"]), t
assert ("topology PASS" if topo["pass"] else "topology FAIL") in reading
sr = nav["o4a"]["overall"]["sr"]
assert f"O4A succeeds in {100 * sr:.3g} %" in reading, (sr, reading)
assert nav["oracle"]["overall"]["spl"] > 0.9, nav["oracle"]["overall"]  # the harness, not the models
for m in ("o4a", "o4a_graph", "ving", "ving_oracle", "random", "oracle"):
    assert nav[m]["overall"]["episodes"] == 8, (m, nav[m]["overall"]["episodes"])  # 2 a bin
robust = json.load(open(os.path.join(out, "robustness/robustness.json")))
names = [c["name"] for c in robust["conditions"]]
assert names == ["exact", "actuation0.5", "actuation1", "actuation2", "changes3", "changes6"], names
assert all(c["report"]["o4a"]["overall"]["episodes"] == 4 for c in robust["conditions"])  # 1 a bin
assert "| 6 moved | o4a |" in md and "robustness/robustness.png" in md
PY

# Resumable: a second run keeps the dataset and the reports it finds valid.
"$O4A" demo --quick --threads 1 --out "$OUT/demo" > "$OUT/second.txt" 2>/dev/null || fail "second run failed"
grep -q "kept the existing, valid data.h5" "$OUT/second.txt" || fail "second run did not keep data.h5"
echo "demo --quick: OK"
