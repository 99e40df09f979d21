#!/usr/bin/env bash
# The navigation recipe on one map, end to end (BENCHMARKS.md's per-map O4A numbers): collect with
# configs/long.yaml, `o4a train all` (about 70 min on 2 cores: run nothing else beside it), then
# `o4a navigate eval` on seeds 1000 and 3000, 200 episodes per bin, O4A and o4a_graph.
# Usage: bench/navigation_recipe.sh BUILD_DIR MAP OUT [--set key=value …]   (--set goes to every step)
# Resumable: a step whose output is already there is skipped. EPISODES=K sets the episodes per bin.
# BASELINES=1 also runs the baselines and ablations on seed 1000 (OUT/baselines1000, same episodes).
set -euo pipefail
BUILD=$1 MAP=$2 OUT=$3
shift 3
ROOT=$(cd "$(dirname "$0")/.." && pwd)
O4A="$BUILD/o4a"
mkdir -p "$OUT"
log() { echo "[$(date +%H:%M:%S)] $*"; }

if [ ! -f "$OUT/data.h5" ]; then
  log "collect $MAP"
  "$O4A" collect --map "$MAP" --config "$ROOT/configs/long.yaml" --seed 1 "$@" --out "$OUT/data.h5" > "$OUT/collect.log" 2>&1
fi
if [ ! -f "$OUT/train.done" ]; then  # train all resumes from its checkpoints
  log "train all (progress in $OUT/train.log)"
  resume=(); [ -d "$OUT/bundle" ] && resume=(--resume)
  "$O4A" train all --data "$OUT/data.h5" --config "$ROOT/configs/long.yaml" "$@" "${resume[@]}" --out "$OUT/bundle" \
    > "$OUT/train.log" 2>&1
  touch "$OUT/train.done"
fi
for seed in 1000 3000; do
  if [ ! -f "$OUT/nav$seed/navigation_report.json" ]; then
    log "navigate eval, seed $seed"
    "$O4A" navigate eval --bundle "$OUT/bundle" --map "$MAP" --episodes-per-bin "${EPISODES:-200}" --seed "$seed" \
      --methods o4a,o4a_graph --data "$OUT/data.h5" --no-trace "$@" --out "$OUT/nav$seed" > "$OUT/nav$seed.log" 2>&1
  fi
done
BASELINE_METHODS=ving_oracle,random,sptm,ving,no_repulsor,no_attractor,oracle
if [ "${BASELINES:-0}" = 1 ] && [ ! -f "$OUT/baselines1000/navigation_report.json" ]; then
  log "navigate eval, seed 1000, $BASELINE_METHODS"
  "$O4A" navigate eval --bundle "$OUT/bundle" --map "$MAP" --episodes-per-bin "${EPISODES:-200}" --seed 1000 \
    --methods "$BASELINE_METHODS" --data "$OUT/data.h5" --no-trace "$@" --out "$OUT/baselines1000" \
    > "$OUT/baselines1000.log" 2>&1
fi
/usr/bin/python3 - "$OUT" "$MAP" <<'PY'
import json, sys
out, name = sys.argv[1], sys.argv[2]
bins = ["easy", "medium", "hard", "very_hard"]
runs = [(f"nav{seed}", seed) for seed in (1000, 3000)] + [("baselines1000", 1000)]
for folder, seed in runs:
    try:
        report = json.load(open(f"{out}/{folder}/navigation_report.json"))
    except FileNotFoundError:
        continue  # the baselines are optional
    for method, m in report.items():
        print(f"{name} seed {seed} {method:12s} SR " + " / ".join(f"{m[b]['sr']:.2f}" for b in bins) +
              f"  overall {m['overall']['sr']:.3f}  SPL {m['overall']['spl']:.3f}  CFT {m['overall']['cft']:.3f}")
PY
