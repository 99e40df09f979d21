#!/usr/bin/env bash
# How a trained bundle navigates in a world that changed after it learned (BENCHMARKS.md,
# "Robustness"): `o4a navigate robustness` on each test seed — one evaluation of O4A per
# condition (exact, actuationS, changesK, light, cameras: see `o4a navigate robustness --help`) —
# then OUT/robustness.json / .md with SR, SPL and CFT per bin and condition, averaged over the
# seeds. A bundle trained on a noisy collection (configs/realistic.yaml) keeps its own sim keys
# in every condition, the condition's on top.
#
# usage: bench/robustness.sh BUILD_DIR BUNDLE MAP DATA OUT [CONDITION …]
#   SEEDS (default "1000 3000"), EPISODES per bin (default 200), CONFIG (default the bundle's own),
#   THREADS (default all cores)
# Resumable: a condition whose report is there is kept.
set -euo pipefail
BUILD=$(cd "${1:?BUILD_DIR}" && pwd)
BUNDLE=${2:?BUNDLE} MAP=${3:?MAP} DATA=${4:?DATA} OUT=${5:?OUT}
shift 5
CONDITIONS=$(IFS=,; echo "$*")
[ -z "$CONDITIONS" ] && CONDITIONS=exact,changes3,changes6,light,cameras,actuation0.5,actuation1,actuation2
SEEDS=${SEEDS:-1000 3000}
EPISODES=${EPISODES:-200}
config=(); [ -n "${CONFIG:-}" ] && config=(--config "$CONFIG")
mkdir -p "$OUT"

for seed in $SEEDS; do
  echo "[$(date +%H:%M:%S)] seed $seed: $CONDITIONS"
  "$BUILD/o4a" navigate robustness --bundle "$BUNDLE" --map "$MAP" --data "$DATA" --episodes-per-bin "$EPISODES" \
    --seed "$seed" --conditions "$CONDITIONS" ${THREADS:+--threads "$THREADS"} "${config[@]}" \
    --out "$OUT/seed$seed" > "$OUT/seed$seed.log" 2>&1 || { echo "failed: see $OUT/seed$seed.log" >&2; exit 1; }
done

/usr/bin/python3 - "$OUT" "$SEEDS" <<'PY'
import json, sys
out, seeds = sys.argv[1], sys.argv[2].split()
bins = ["easy", "medium", "hard", "very_hard"]
runs = [json.load(open(f"{out}/seed{s}/robustness.json"))["conditions"] for s in seeds]
table = {}
for k, c in enumerate(runs[0]):
    reports = [r[k]["report"]["o4a"] for r in runs]
    table[c["label"]] = {b: {m: sum(r[b][m] for r in reports) / len(reports) for m in ("sr", "spl", "cft")}
                         for b in bins + ["overall"]}
json.dump({"seeds": seeds, "conditions": table}, open(f"{out}/robustness.json", "w"), indent=1)
lines = ["| condition | SR easy / medium / hard / very hard | SR overall | SPL | CFT |", "|---|---|---|---|---|"]
for c, t in table.items():
    lines.append(f"| {c} | " + " / ".join(f"{t[b]['sr']:.3f}" for b in bins) +
                 f" | {t['overall']['sr']:.3f} | {t['overall']['spl']:.3f} | {t['overall']['cft']:.3f} |")
open(f"{out}/robustness.md", "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
print(f"pictures: {out}/seed*/robustness.png")
PY
