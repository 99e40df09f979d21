#!/usr/bin/env bash
# End-to-end test of the CLI on tiny inputs: every subcommand of the foundation issue
# runs, writes what it says, and fails clearly on bad input.
set -euo pipefail
O4A=$1
OUT=$2
rm -rf "$OUT" && mkdir -p "$OUT"
fail() { echo "FAIL: $*" >&2; exit 1; }

# maps list: one map a line, the default first.
"$O4A" maps list > "$OUT/maps.txt"
[ "$(sed -n 2p "$OUT/maps.txt" | awk "{print \$1}")" = "apartment" ] || fail "default map is not listed first"
[ "$(grep -vc '^#' "$OUT/maps.txt")" -ge 5 ] || fail "fewer than five built-in maps"

"$O4A" maps show office_loop --out "$OUT/office.png" >/dev/null
[ -s "$OUT/office.png" ] || fail "maps show wrote nothing"
"$O4A" maps export random:seed=4,area=70 --out "$OUT/r4.yaml" >/dev/null
"$O4A" maps show "$OUT/r4.yaml" --out "$OUT/r4.png" >/dev/null

"$O4A" render --map apartment --pose 2,2,30 --out "$OUT/view.png" >/dev/null
/usr/bin/python3 - "$OUT/view.png" <<'PY'
import sys, zlib, struct
data = open(sys.argv[1], "rb").read()
assert data[:8] == b"\x89PNG\r\n\x1a\n"
w, h = struct.unpack(">II", data[16:24])
assert (w, h) == (64 * 2 + 2, 64), (w, h)  # front | gap | back
PY

"$O4A" collect --map apartment --map random:seed=2,area=60 --trajectories 2 --steps 20 \
  --image-size 32 --seed 3 --out "$OUT/data.h5" > "$OUT/collect.txt" 2>/dev/null
/usr/bin/python3 - "$OUT/data.h5" <<'PY'
import sys, h5py
with h5py.File(sys.argv[1], "r") as f:
    envs = f.attrs["environments"].split(",")
    assert envs == ["apartment", "random_s2_a60"], envs
    for e in envs:
        g = f["envs"][e]
        assert g["front"].shape == (40, 32, 32, 3), g["front"].shape
        assert list(g["traj_length"][:]) == [20, 20]
        assert g["gt/pose"].shape == (40, 3)
PY
# tools/coverage.py poses reads a map by its YAML or its built-in name alike, and names a map it cannot find
"$O4A" collect --map apartment --trajectories 2 --steps 20 --image-size 32 --seed 3 --out "$OUT/one.h5" >/dev/null 2>&1
COVERAGE="$(dirname "$0")/../../tools/coverage.py"
BY_NAME=$(/usr/bin/python3 "$COVERAGE" poses "$OUT/one.h5" apartment | tail -n +2)
BY_YAML=$(/usr/bin/python3 "$COVERAGE" poses "$OUT/one.h5" "$(dirname "$0")/../../maps/apartment.yaml" | tail -n +2)
[ -n "$BY_NAME" ] && [ "$BY_NAME" = "$BY_YAML" ] || fail "tools/coverage.py poses: the map's name and its YAML disagree"
if /usr/bin/python3 "$COVERAGE" poses "$OUT/one.h5" atlantis 2> "$OUT/err_cov.txt"; then fail "tools/coverage.py took an unknown map"; fi
grep -q "atlantis: no such map" "$OUT/err_cov.txt" || fail "tools/coverage.py: unknown map not named"
# ... and names a file that is not a dataset (tools/common.py, shared by the tools that read one map's data).
if /usr/bin/python3 "$COVERAGE" poses "$OUT/view.png" apartment 2> "$OUT/err_cov.txt"; then fail "tools/coverage.py took a PNG"; fi
grep -q "view.png: not a readable HDF5 file" "$OUT/err_cov.txt" || fail "tools/coverage.py: unreadable data not named"

# Bad input: a clear error naming the problem, exit code 2, no crash.
set +e
"$O4A" render --map atlantis --pose 0,0,0 --out "$OUT/x.png" 2> "$OUT/err.txt"; rc=$?
set -e
[ $rc -eq 2 ] || fail "unknown map: expected exit 2, got $rc"
grep -q "unknown map" "$OUT/err.txt" || fail "unknown map: message missing"
set +e
"$O4A" collect --map apartment --set collect.stepz=3 --out "$OUT/y.h5" 2> "$OUT/err2.txt"; rc=$?
set -e
[ $rc -eq 2 ] && grep -q "collect.stepz" "$OUT/err2.txt" || fail "typo in --set not reported"
echo "cli end-to-end ok"

# Training from the CLI on a tiny config, killed mid-run and resumed: the resumed run's
# loss log equals an uninterrupted run's.
TINY=(--set sim.image_width=32 --set sim.image_height=32 --set model.embedding_dim=16 --set model.feature_dim=32
      --set model.encoder_width=8 --set model.ik_hidden=64 --set model.fk_hidden=64 --set model.geo_hidden=64
      --set model.geo_code_dim=8 --set train_local.batch_size=32 --set train_local.checkpoint_every=10
      --set train_local.log_every=5 --set train_local.validation_fraction=0.2 --set train_fk.steps=20
      --set train_fk.batch_size=64 --set train_geodesic.steps=20 --set train_geodesic.batch_size=64
      --set train_geodesic.sources=4 --set graph.radius=10)
"$O4A" collect --map apartment --trajectories 5 --steps 60 --image-size 32 --seed 5 --out "$OUT/tiny.h5" >/dev/null 2>&1
"$O4A" train local --data "$OUT/tiny.h5" --out "$OUT/full" --threads 2 "${TINY[@]}" --set train_local.steps=300 >/dev/null 2>&1
"$O4A" train local --data "$OUT/tiny.h5" --out "$OUT/killed" --threads 2 "${TINY[@]}" --set train_local.steps=300 >/dev/null 2>&1 &
pid=$!
for _ in $(seq 1 600); do
  [ -f "$OUT/killed/logs/local.csv" ] && [ "$(wc -l < "$OUT/killed/logs/local.csv")" -ge 30 ] && break
  sleep 0.1
done
kill -9 $pid 2>/dev/null || fail "the training run finished before it could be killed"
wait $pid 2>/dev/null || true
[ -f "$OUT/killed/checkpoints/local.pt" ] || fail "no checkpoint after the kill"
"$O4A" train local --data "$OUT/tiny.h5" --out "$OUT/killed" --threads 2 "${TINY[@]}" --set train_local.steps=300 --resume \
  > "$OUT/resume.txt" 2>/dev/null
grep -q "resumed at" "$OUT/resume.txt" || fail "resume did not start from the checkpoint"
cmp -s "$OUT/full/logs/local.csv" "$OUT/killed/logs/local.csv" || fail "resumed run differs from the uninterrupted one"

# The rest of the pipeline from the CLI: embed, graph (+ GraphML), fk, geodesic.
"$O4A" embed --bundle "$OUT/full" --data "$OUT/tiny.h5" --out "$OUT/emb.h5" >/dev/null 2>&1
"$O4A" graph build --bundle "$OUT/full" --embeddings "$OUT/emb.h5" --data "$OUT/tiny.h5" --out "$OUT/graph.h5" \
  --graphml "$OUT/graph.graphml" > "$OUT/graph.txt" 2>/dev/null
grep -q "chain" "$OUT/graph.txt" || fail "graph build printed no summary"
# The odometry check tried again on the closures of a graph built without it, without scoring:
# the same graph as a build with the check; another dataset's graph is refused, naming the file.
"$O4A" graph build --bundle "$OUT/full" --embeddings "$OUT/emb.h5" --data "$OUT/tiny.h5" --out "$OUT/unchecked.h5" \
  --set graph.odometry_check_m=0 >/dev/null 2>&1
"$O4A" graph build --bundle "$OUT/full" --embeddings "$OUT/emb.h5" --data "$OUT/tiny.h5" --out "$OUT/checked.h5" \
  --set graph.odometry_check_m=0.5 >/dev/null 2>&1
"$O4A" graph build --bundle "$OUT/full" --embeddings "$OUT/emb.h5" --data "$OUT/tiny.h5" --out "$OUT/rechecked.h5" \
  --set graph.odometry_check_m=0.5 --closures-from "$OUT/unchecked.h5" > "$OUT/recheck.txt" 2>&1
grep -q "closures reused" "$OUT/recheck.txt" || fail "graph build --closures-from printed no summary"
/usr/bin/python3 - "$OUT/checked.h5" "$OUT/rechecked.h5" <<'PY'
import sys, h5py, numpy as np
a, b = (h5py.File(p, "r") for p in sys.argv[1:])
assert all(np.array_equal(a[k][:], b[k][:]) for k in ("edges", "action", "chain", "weight")), "rechecked graph differs"
PY
set +e
"$O4A" graph build --bundle "$OUT/full" --embeddings "$OUT/emb.h5" --data "$OUT/tiny.h5" --out "$OUT/bad.h5" \
  --closures-from "$OUT/tiny.h5" 2> "$OUT/err3.txt"; rc=$?
set -e
[ $rc -eq 2 ] && grep -q "tiny.h5" "$OUT/err3.txt" || fail "graph build --closures-from a dataset: expected exit 2 naming it"
/usr/bin/python3 - "$OUT/graph.graphml" <<'PY'
import sys, xml.etree.ElementTree as ET
ns = {"g": "http://graphml.graphdrawing.org/xmlns"}
root = ET.parse(sys.argv[1]).getroot()
graph = root.find("g:graph", ns)
assert graph.get("edgedefault") == "directed"
assert len(graph.findall("g:node", ns)) == 300
assert len(graph.findall("g:edge", ns)) >= 295  # at least the chain
PY
"$O4A" train fk --bundle "$OUT/full" --embeddings "$OUT/emb.h5" --graph "$OUT/graph.h5" >/dev/null 2>&1
"$O4A" train geodesic --bundle "$OUT/full" --embeddings "$OUT/emb.h5" --graph "$OUT/graph.h5" \
  --set train_geodesic.steps=61 >/dev/null 2>&1
# bundle.yaml records the settings p+ was trained with, not only train local's.
sed -n '/^  train_geodesic:/,/^  [a-z_]*:$/p' "$OUT/full/bundle.yaml" | grep -q "steps: 61" \
  || fail "bundle.yaml does not record train geodesic's --set"
grep -q "geodesic: \[apartment\]" "$OUT/full/bundle.yaml" || fail "bundle lacks the geodesic regressor"
grep -q "fk: true" "$OUT/full/bundle.yaml" || fail "bundle lacks the forward kinematics"

# Analysis on the trained tiny bundle: the graph audit from graph.h5 and from GraphML agree,
# and the topology report is written with its figures.
"$O4A" audit graph --graph "$OUT/graph.h5" --data "$OUT/tiny.h5" --map apartment --out "$OUT/audit" >/dev/null 2>&1
"$O4A" audit graph --graph "$OUT/graph.graphml" --data "$OUT/tiny.h5" --out "$OUT/audit_gml" >/dev/null 2>&1
for f in graph_audit.md graph_audit.json graph.png distortion.png; do
  [ -s "$OUT/audit/$f" ] || fail "audit graph did not write $f"
done
/usr/bin/python3 - "$OUT/audit/graph_audit.json" "$OUT/audit_gml/graph_audit.json" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:])
assert a["nodes"] == 300 and a["edge_classes"]["chain"] == 295, a["edge_classes"]
ca, cb = a["edge_classes"], b["edge_classes"]
for k in ("chain", "closure", "near_miss"):
    assert ca[k] == cb[k], (ca, cb)
# Walls make some short spurious edges wormholes; straight lines cannot see that.
assert ca["spurious"] + ca["wormhole"] == cb["spurious"] + cb["wormhole"] and ca["wormhole"] >= cb["wormhole"], (ca, cb)
assert a["geodesic_from_map"] and not b["geodesic_from_map"]
assert 0.0 <= a["loop_closures"]["precision"] <= 1.0
PY
"$O4A" topology --embeddings "$OUT/emb.h5" --bundle "$OUT/full" --data "$OUT/tiny.h5" --map apartment \
  --out "$OUT/topology" >/dev/null 2>&1
for f in topology_report.md topology_report.json fig4_pca_g.png pca_h.png isomap_aligned.png isomap_persistence.png; do
  [ -s "$OUT/topology/$f" ] || fail "topology did not write $f"
done
/usr/bin/python3 -c "import json,sys; j=json.load(open(sys.argv[1])); assert j['isomap']['nodes']==300 and j['isomap_verdict']['topology']['expected_b1']==3, j['isomap']" "$OUT/topology/topology_report.json"
# The model audit on the tiny bundle's own frames: every consecutive pair scored, p+ against the map's geodesics,
# and the numbers a share or a rank correlation can be.
"$O4A" audit model --bundle "$OUT/full" --data "$OUT/tiny.h5" --out "$OUT/model_audit" > "$OUT/model_audit.txt" 2>&1 ||
  fail "audit model failed: $(cat "$OUT/model_audit.txt")"
/usr/bin/python3 - "$OUT/model_audit/model_audit.json" <<'PY'
import json, sys
a = json.load(open(sys.argv[1]))["environments"]["apartment"]
assert a["frames"] == 300 and a["consecutive_pairs"] == 295, a
assert sum(map(sum, a["ik_confusion"])) <= 295 and 0.0 <= a["ik_action_accuracy"] <= 1.0, a
assert a["geodesic_pairs"] > 1500 and -1.0 <= a["geodesic_spearman"] <= 1.0, a
assert 0.0 <= a["geodesic_step_agreement"] <= 1.0 and a["fk_error_per_step_median"] > 0, a
PY
if "$O4A" audit model --bundle "$OUT/full" --data "$OUT/graph.h5" --out "$OUT/bad_model" 2> "$OUT/bad_model.txt"; then
  fail "audit model accepted a graph as its dataset"
fi
grep -q "graph.h5" "$OUT/bad_model.txt" || fail "unclear audit model error: $(cat "$OUT/bad_model.txt")"
# A graph that does not belong to the dataset is refused, naming both files.
if "$O4A" audit graph --graph "$OUT/graph.h5" --data "$OUT/data.h5" --out "$OUT/bad" 2> "$OUT/bad.txt"; then
  fail "audit accepted a graph of another dataset"
fi
grep -q "graph.h5" "$OUT/bad.txt" && grep -q "frames" "$OUT/bad.txt" || fail "unclear mismatch error: $(cat "$OUT/bad.txt")"

"$O4A" train all --data "$OUT/tiny.h5" --out "$OUT/all" --threads 2 "${TINY[@]}" --set train_local.steps=50 \
  > "$OUT/all.txt" 2>/dev/null
for f in backbone.pt ik.pt fk.pt geodesic/apartment.pt embeddings.h5 graph.h5 logs/local.csv logs/fk.csv; do
  [ -s "$OUT/all/$f" ] || fail "train all did not write $f"
done
echo "cli training end-to-end ok"

# Navigation on the tiny bundle: every method runs, the JSON has every number keyed
# method -> bin -> metric, the oracle succeeds, and calibration writes a usable tuned.yaml.
"$O4A" navigate eval --bundle "$OUT/all" --map apartment --episodes-per-bin 2 --max-steps 120 \
  --methods o4a,random,sptm,ving,no_repulsor,no_attractor,oracle,o4a_graph --out "$OUT/nav" > "$OUT/nav.txt" 2>/dev/null
grep -q "| oracle |" "$OUT/nav.txt" || fail "navigate eval printed no table"
grep -q "How the episodes end" "$OUT/nav/navigation_report.md" || fail "the navigation report has no diagnosis"
grep -q "navigation_endings.png" "$OUT/nav/navigation_report.md" || fail "the navigation report shows no endings figure"
/usr/bin/python3 - "$OUT/nav/navigation_endings.png" <<'PY' || fail "navigation_endings.png is not a bar per method"
import sys, struct
data = open(sys.argv[1], "rb").read()
assert data[:8] == b"\x89PNG\r\n\x1a\n"
w, h = struct.unpack(">II", data[16:24])
assert w >= 8 * 90 and h > 320, (w, h)  # eight methods side by side, a legend below
PY
/usr/bin/python3 - "$OUT/nav/navigation_report.json" "$OUT/nav/episodes.jsonl" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
methods = ["o4a", "random", "sptm", "ving", "no_repulsor", "no_attractor", "oracle", "o4a_graph"]
for m in methods:
    for b in ["easy", "medium", "hard", "very_hard", "overall"]:
        for k in ["sr", "ssr", "spl", "soft_spl", "dtg", "collisions", "cft", "stop_near", "stop_far",
                  "missed_stop", "lost", "turn_share", "forward_masked_share"]:
            assert k in r[m][b] and k + "_ci95" in r[m][b], (m, b, k)
        assert r[m][b]["episodes"] == (8 if b == "overall" else 2), (m, b, r[m][b]["episodes"])
assert r["oracle"]["overall"]["sr"] == 1.0, r["oracle"]["overall"]
assert r["oracle"]["overall"]["spl"] > 0.9, r["oracle"]["overall"]
for m in methods:  # every episode ends one way
    o = r[m]["overall"]
    ends = o["sr"] + o["stop_near"] + o["stop_far"] + o["missed_stop"] + o["lost"]
    assert abs(ends - 1) < 1e-9, (m, o)
assert r["oracle"]["overall"]["forward_masked_share"] is None  # scores no candidates
episodes = [json.loads(l) for l in open(sys.argv[2])]
assert len(episodes) == 8 * 8
o4a = [e for e in episodes if e["method"] == "o4a"][0]
assert len(o4a["poses"]) == len(o4a["actions"]) == len(o4a["potentials"]) and len(o4a["potentials"][0]) in (0, 3)
assert len(o4a["goal_distances"]) == len(o4a["attractors"]) == len(o4a["poses"])
for pots, atts in zip(o4a["potentials"], o4a["attractors"]):  # potential = attractor + repulsor (≥ 0)
    assert len(pots) == len(atts)
    assert all(p is None or p >= a - 1e-6 for p, a in zip(pots, atts)), (pots, atts)
assert all(d > 0 for d in o4a["goal_distances"]), o4a["goal_distances"]
PY
/usr/bin/python3 - "$OUT/nav/navigation_report.json" "$OUT/nav/navigation_report.md" <<'PY' ||
import json, sys
r = json.load(open(sys.argv[1]))
rows = {l.split("|")[1].strip(): l.split("|")[2:-1] for l in open(sys.argv[2]) if l.count("|") == 16}
for m, cells in rows.items():  # Table I's cells: each bin's SR and SPL, then overall SR, SPL, SSR, soft-SPL, DTG, CFT
    if m in r:
        for cell, value in zip(cells, [r[m][b][k] for b in ("easy", "medium", "hard", "very_hard") for k in ("sr", "spl")] +
                               [r[m]["overall"][k] for k in ("sr", "spl", "ssr", "soft_spl", "dtg", "cft")]):
            shown = float(cell.split("±")[0])
            assert abs(shown - value) <= 5e-3 * abs(value) + 1e-12, (m, cell, value)
assert len([m for m in rows if m in r]) == 8, rows.keys()
PY
  fail "the navigation report's table does not show the JSON's means to three digits"
# The stop-rule diagnosis reads the log: its SR is the report's, its replay table is whole.
STOPS=$(/usr/bin/python3 "$(dirname "$0")/../../tools/episodes.py" stop-rule "$OUT/nav/episodes.jsonl") ||
  fail "tools/episodes.py stop-rule failed on the episode log"
/usr/bin/python3 - "$OUT/nav/navigation_report.json" "$STOPS" <<'PY' || fail "tools/episodes.py stop-rule disagrees with the report"
import json, re, sys
sr = json.load(open(sys.argv[1]))["o4a"]["overall"]["sr"]
out = sys.argv[2]
assert abs(float(re.search(r"SR ([0-9.]+)", out).group(1)) - sr) < 1e-3, (sr, out)
rows = [l for l in out.splitlines() if re.match(r"^0\.[0-9]+ [0-9.]+ ", l)]
assert len(rows) == 4 and all(len(r.split()) == 6 for r in rows), out
PY
"$O4A" navigate calibrate --bundle "$OUT/all" --map apartment --method o4a --episodes-per-bin 1 --max-steps 40 \
  --budget 3 --out "$OUT/tuned.yaml" >/dev/null 2>&1
grep -q "nav.stop_threshold" "$OUT/tuned.yaml" || fail "calibrate wrote no threshold"
grep -q "nav.repulsor_weight" "$OUT/tuned.yaml" || fail "calibrate did not tune o4a's repulsor weight"
# Without p+, the weight only scales the potential: not tuned.
"$O4A" navigate calibrate --bundle "$OUT/all" --map apartment --method no_attractor --episodes-per-bin 1 --max-steps 20 \
  --budget 2 --out "$OUT/tuned_ablation.yaml" >/dev/null 2>&1
grep -q "nav.stop_threshold" "$OUT/tuned_ablation.yaml" || fail "calibrate wrote no threshold for no_attractor"
! grep -q "nav.repulsor_weight" "$OUT/tuned_ablation.yaml" || fail "calibrate tuned no_attractor's repulsor weight"
"$O4A" navigate eval --bundle "$OUT/all" --map apartment --episodes-per-bin 1 --max-steps 40 --methods o4a \
  --tuned "$OUT/tuned.yaml" --out "$OUT/nav_tuned" >/dev/null 2>&1
grep -q "tuned.yaml" "$OUT/nav_tuned/navigation_report.md" || fail "eval did not say it used the tuned thresholds"
# The tuned values are applied: a stop threshold nobody can miss stops every episode at once,
# one nobody can meet (0) lets every episode run to the step limit.
for T in 1000000 0; do
  printf 'o4a:\n  nav.stop_threshold: %s\n' "$T" > "$OUT/stop_$T.yaml"
  "$O4A" navigate eval --bundle "$OUT/all" --map apartment --episodes-per-bin 1 --max-steps 40 --methods o4a \
    --tuned "$OUT/stop_$T.yaml" --out "$OUT/nav_stop_$T" >/dev/null 2>&1
done
/usr/bin/python3 - "$OUT/nav_stop_1000000/episodes.jsonl" "$OUT/nav_stop_0/episodes.jsonl" \
  "$OUT/nav_stop_0/navigation_report.json" <<'PY' \
  || fail "eval --tuned did not apply the tuned stop threshold"
import json, sys
now, never = ([json.loads(l) for l in open(p)] for p in sys.argv[1:3])
assert now and all(len(e["actions"]) <= 1 and e["status"] == "reached" for e in now), \
    [(len(e["actions"]), e["status"]) for e in now]
assert never and all(e["status"] != "reached" for e in never), [e["status"] for e in never]
# Never stopping, O4A scores its candidates at every decision: the masked share is a share.
masked = json.load(open(sys.argv[3]))["o4a"]["overall"]["forward_masked_share"]
assert masked is not None and 0 <= masked <= 1, masked
PY
# The paired comparison of those two evaluations (the same episodes) is the difference of their SRs.
PAIRED=$(/usr/bin/python3 "$(dirname "$0")/../../tools/episodes.py" paired "$OUT/nav_stop_1000000/episodes.jsonl" \
  "$OUT/nav_stop_0/episodes.jsonl") || fail "tools/episodes.py paired failed on two logs of the same episodes"
/usr/bin/python3 - "$OUT/nav_stop_1000000/navigation_report.json" "$OUT/nav_stop_0/navigation_report.json" \
  "$PAIRED" <<'PY' || fail "tools/episodes.py paired disagrees with the reports"
import json, re, sys
a, b = (json.load(open(p))["o4a"]["overall"]["sr"] for p in sys.argv[1:3])
change = float(re.search(r"success [0-9.]+ -> [0-9.]+, paired change ([-+][0-9.]+)", sys.argv[3]).group(1))
assert abs(change - (b - a)) < 1e-3, (a, b, sys.argv[3])
PY
! /usr/bin/python3 "$(dirname "$0")/../../tools/episodes.py" paired "$OUT/nav_stop_0/episodes.jsonl" \
  "$OUT/nav/episodes.jsonl" 2>/dev/null || fail "tools/episodes.py paired compared other episodes"
# A world that changed after learning: one eval per condition, each condition's keys applied (the
# noisier wheels change the paths walked, never stopping), read back on a second run, an unknown
# condition refused.
"$O4A" navigate robustness --bundle "$OUT/all" --map apartment --episodes-per-bin 1 --max-steps 40 \
  --conditions exact,actuation2,changes3 --set nav.stop_threshold=0 --out "$OUT/robust" >/dev/null 2>&1 ||
  fail "navigate robustness failed"
/usr/bin/python3 - "$OUT/robust" <<'PY' || fail "navigate robustness wrote a wrong report"
import json, os, sys
out = sys.argv[1]
r = json.load(open(f"{out}/robustness.json"))
assert [c["name"] for c in r["conditions"]] == ["exact", "actuation2", "changes3"], r["conditions"]
assert r["conditions"][1]["set"] == ["sim.actuation_noise_scale=2", "sim.allow_sliding=true"], r["conditions"][1]
assert r["conditions"][2]["changes"] == 3
for c in r["conditions"]:
    assert c["report"]["o4a"]["overall"]["episodes"] == 4, c
walked = {n: [json.loads(l)["path_length"] for l in open(f"{out}/{n}/episodes.jsonl")] for n in ("exact", "actuation2")}
assert walked["exact"] != walked["actuation2"], walked
assert os.path.getsize(f"{out}/robustness.png") > 1000 and "| 3 moved | o4a |" in open(f"{out}/robustness.md").read()
PY
"$O4A" navigate robustness --bundle "$OUT/all" --map apartment --episodes-per-bin 1 --max-steps 40 \
  --conditions exact,actuation2 --set nav.stop_threshold=0 --out "$OUT/robust" 2>/dev/null | grep -q "actuation2: kept" || fail "robustness did not resume"
if "$O4A" navigate robustness --bundle "$OUT/all" --map apartment --conditions exact,hail --out "$OUT/x" 2> "$OUT/h.txt"; then
  fail "an unknown robustness condition was accepted"
fi
grep -q "hail" "$OUT/h.txt" || fail "unclear unknown-condition error"
if "$O4A" navigate eval --bundle "$OUT/all" --map apartment --methods o4a,teleport --out "$OUT/x" 2> "$OUT/m.txt"; then
  fail "an unknown method was accepted"
fi
grep -q "teleport" "$OUT/m.txt" || fail "unclear unknown-method error"
# The paper's ViNG walks to the graph's nodes: it needs the graph's own dataset for their poses.
if "$O4A" navigate eval --bundle "$OUT/all" --map apartment --methods ving_oracle --out "$OUT/x" 2> "$OUT/v.txt"; then
  fail "ving_oracle ran without the nodes' poses"
fi
grep -q -- "--data" "$OUT/v.txt" || fail "unclear error for ving_oracle without --data: $(cat "$OUT/v.txt")"
if "$O4A" navigate eval --bundle "$OUT/all" --map apartment --methods ving_oracle --data "$OUT/data.h5" \
  --out "$OUT/x" 2> "$OUT/v.txt"; then
  fail "ving_oracle accepted another dataset's poses"
fi
grep -q "data.h5" "$OUT/v.txt" && grep -q "frames" "$OUT/v.txt" || fail "unclear mismatch error: $(cat "$OUT/v.txt")"
"$O4A" navigate eval --bundle "$OUT/all" --map apartment --episodes-per-bin 1 --max-steps 40 --methods ving,ving_oracle \
  --data "$OUT/tiny.h5" --out "$OUT/nav_ving" >/dev/null 2>&1 || fail "ving_oracle failed with the graph's dataset"
# (Its walk is unit-tested on an analytic model: this tiny bundle's f† calls most goals reachable at once.)
/usr/bin/python3 - "$OUT/nav_ving/navigation_report.json" "$OUT/nav_ving/episodes.jsonl" <<'PY' \
  || fail "ving_oracle's episodes are not in the report"
import json, sys
r = json.load(open(sys.argv[1]))
for b in ["easy", "medium", "hard", "very_hard"]:
    assert r["ving_oracle"][b]["episodes"] == 1 and 0 <= r["ving_oracle"][b]["sr"] <= 1, r["ving_oracle"][b]
eps = [json.loads(l) for l in open(sys.argv[2]) if json.loads(l)["method"] == "ving_oracle"]
assert len(eps) == 4 and all(e["status"] in ("reached", "timeout") for e in eps), [e["status"] for e in eps]
assert all(len(e["actions"]) == e["steps"] + (e["status"] == "reached") for e in eps), \
    [(len(e["actions"]), e["steps"], e["status"]) for e in eps]
PY
# With --data, success by goal coverage: each goal's count of frames within 0.5 m and 30 degrees,
# recounted here from the dataset's poses, and the buckets of goal_coverage.json adding up.
grep -q "Success by how well the data covers the goal" "$OUT/nav_ving/navigation_report.md" \
  || fail "the navigation report has no goal coverage section"
/usr/bin/python3 - "$OUT/tiny.h5" "$OUT/nav_ving/episodes.jsonl" "$OUT/nav_ving/goal_coverage.json" <<'PY' \
  || fail "goal coverage is miscounted"
import json, sys, h5py, numpy as np
poses = h5py.File(sys.argv[1], "r")["envs/apartment/gt/pose"][:]
eps = [json.loads(l) for l in open(sys.argv[2])]
for e in eps:
    gx, gy, gt = e["goal"]
    near = np.hypot(poses[:, 0] - gx, poses[:, 1] - gy) < 0.5
    facing = np.abs((poses[:, 2] - gt + np.pi) % (2 * np.pi) - np.pi) < np.radians(30)
    assert e["goal_coverage"] == int((near & facing).sum()), (e["goal"], e["goal_coverage"])
cov = json.load(open(sys.argv[3]))
for m in ("ving", "ving_oracle"):
    assert sum(b["episodes"] for b in cov["methods"][m].values()) == 4, cov["methods"][m]
PY
echo "cli navigation end-to-end ok"

# The point-cloud tools: a noisy circle has one long-lived hole; Isomap of a 3-D spiral
# strip unrolls it; bad input is refused with the file named.
/usr/bin/python3 - "$OUT" <<'PY'
import sys, numpy as np
rng = np.random.default_rng(0)
a = rng.uniform(0, 2 * np.pi, 600); r = rng.uniform(0.9, 1.0, 600)
np.savetxt(sys.argv[1] + "/circle.csv", np.c_[r * np.cos(a), r * np.sin(a)], delimiter=",")
t = rng.uniform(1.5 * np.pi, 4.5 * np.pi, 1500); h = rng.uniform(0, 10, 1500)
np.save(sys.argv[1] + "/roll.npy", np.c_[t * np.cos(t), h, t * np.sin(t)])
arc = 0.5 * (t * np.sqrt(1 + t * t) + np.arcsinh(t))  # the unrolled coordinate
np.save(sys.argv[1] + "/roll_truth.npy", np.c_[arc, h])
open(sys.argv[1] + "/ragged.csv", "w").write("1,2\n3\n")
PY
"$O4A" persistence --points "$OUT/circle.csv" --out "$OUT/bars.csv" --png "$OUT/bars.png" >/dev/null
[ -s "$OUT/bars.png" ] || fail "persistence wrote no diagram"
[ "$(awk -F, 'NR > 1 && $1 == 1 && $3 - $2 > 0.5' "$OUT/bars.csv" | wc -l)" -eq 1 ] || fail "circle: not exactly one hole"
"$O4A" isomap --points "$OUT/roll.npy" --k 10 --dims 2 --out "$OUT/roll_iso.csv" >/dev/null
/usr/bin/python3 - "$OUT/roll_iso.csv" "$OUT/roll_truth.npy" <<'PY'
import sys, numpy as np
from scipy.spatial import procrustes
y = np.loadtxt(sys.argv[1], delimiter=","); t = np.load(sys.argv[2])
assert y.shape == (1500, 2), y.shape
_, _, d = procrustes(t, y)
assert d < 0.05, d  # the roll is unrolled
PY
if "$O4A" isomap --points "$OUT/ragged.csv" --out "$OUT/x.csv" 2> "$OUT/ragged.txt"; then fail "ragged CSV accepted"; fi
grep -q "ragged.csv" "$OUT/ragged.txt" && grep -q "columns" "$OUT/ragged.txt" || fail "unclear CSV error"
echo "cli analysis end-to-end ok"
