#!/usr/bin/env bash
# One map of the generalisation sweep (BENCHMARKS.md, "Evaluation protocol"): the frozen recipe
# end to end on a map it was not tuned on — collect, `o4a train all`, `o4a navigate eval` on the
# test seeds — and OUT/result.json with SR / SPL / CFT by bin per seed and the CPU seconds of each
# step. Each map is an independent job; bench/generalisation_merge.py merges their results.
#
# usage: bench/generalisation.sh BUILD_DIR MAP OUT [--set key=value …]
#   CONFIG    the recipe (default configs/long.yaml; configs/paper.yaml for the paper's row)
#   SEEDS     test seeds (default "1000 3000"); EPISODES per bin (default 200)
#   METHODS   default o4a,ving_oracle,random: O4A and the baselines it must beat
# Resumable: a step whose output is there is skipped (train all resumes from its checkpoints).
#
# The whole sweep, one job per line of bench/generalisation_maps.txt:
#   GNU parallel:  parallel -j1 --colsep ' ' bench/generalisation.sh build {1} runs/sweep/{2} \
#                    :::: bench/generalisation_maps.txt
#   Slurm:         sbatch --array=1-$(grep -vc '^#' bench/generalisation_maps.txt) --cpus-per-task=2 --wrap \
#                    'read -r MAP NAME < <(grep -v "^#" bench/generalisation_maps.txt | sed -n "${SLURM_ARRAY_TASK_ID}p");
#                     bench/generalisation.sh build "$MAP" "runs/sweep/$NAME"'
#   then:          bench/generalisation_merge.py runs/sweep/*/result.json --out runs/sweep/report
set -euo pipefail
BUILD=$(cd "${1:?BUILD_DIR}" && pwd)
MAP=${2:?MAP}
OUT=${3:?OUT}
shift 3
EXTRA=("$@")
ROOT=$(cd "$(dirname "$0")/.." && pwd)
CONFIG=${CONFIG:-$ROOT/configs/long.yaml}
SEEDS=${SEEDS:-1000 3000}
EPISODES=${EPISODES:-200}
METHODS=${METHODS:-o4a,ving_oracle,random}
O4A="$BUILD/o4a"
mkdir -p "$OUT"
log() { echo "[$(date +%H:%M:%S)] $MAP: $*"; }

# step NAME LOG COMMAND…: runs it with its output in LOG and appends "NAME user_s sys_s wall_s" to
# OUT/cpu.txt (bash's own `time`, so that the children's CPU counts).
step() {
  local name=$1 logfile=$2
  shift 2
  local TIMEFORMAT="$name %U %S %R"
  { time "$@" > "$logfile" 2>&1; } 2>> "$OUT/cpu.txt"
}

if [ ! -f "$OUT/data.h5" ]; then
  log "collect"
  step collect "$OUT/collect.log" "$O4A" collect --map "$MAP" --config "$CONFIG" --seed 1 "${EXTRA[@]}" \
    --out "$OUT/data.h5"
fi
if [ ! -f "$OUT/train.done" ]; then
  log "train all (progress in $OUT/train.log)"
  resume=()
  [ -d "$OUT/bundle" ] && resume=(--resume)
  step train "$OUT/train.log" "$O4A" train all --data "$OUT/data.h5" --config "$CONFIG" "${EXTRA[@]}" \
    "${resume[@]}" --out "$OUT/bundle"
  touch "$OUT/train.done"
fi
for seed in $SEEDS; do
  [ -f "$OUT/nav$seed/navigation_report.json" ] && continue
  log "navigate eval, seed $seed"
  step "eval$seed" "$OUT/nav$seed.log" "$O4A" navigate eval --bundle "$OUT/bundle" --map "$MAP" \
    --episodes-per-bin "$EPISODES" --seed "$seed" --methods "$METHODS" --data "$OUT/data.h5" --config "$CONFIG" \
    --no-trace "${EXTRA[@]}" --out "$OUT/nav$seed"
done

"$O4A" maps list "$MAP" > "$OUT/map.txt"
COMMIT=$(git -C "$ROOT" rev-parse --short HEAD 2> /dev/null || echo unknown)
/usr/bin/python3 - "$OUT" "$MAP" "$CONFIG" "$COMMIT" "$SEEDS" <<'PY'
import json, os, re, sys
out, spec, config, commit, seeds = sys.argv[1:6]
row = [l for l in open(f"{out}/map.txt") if not l.startswith("#")][0].split()
cpu = {}
for line in open(f"{out}/cpu.txt"):  # a resumed step adds up
    name, user, system, wall = line.split()
    cpu.setdefault(name, {"cpu_s": 0.0, "wall_s": 0.0})
    cpu[name]["cpu_s"] += float(user) + float(system)
    cpu[name]["wall_s"] += float(wall)
collected = re.search(r"(\d+) frames", open(f"{out}/collect.log").read())
result = {
    "map": spec, "config": os.path.basename(config), "commit": commit,
    "navigable_m2": float(row[1]), "holes": int(row[3]),
    "frames": int(collected.group(1)) if collected else None,
    "steps": cpu,
    "seeds": {s: json.load(open(f"{out}/nav{s}/navigation_report.json")) for s in seeds.split()},
}
json.dump(result, open(f"{out}/result.json", "w"), indent=1)
print(f"wrote {out}/result.json")
PY
