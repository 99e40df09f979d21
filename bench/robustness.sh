#!/usr/bin/env bash
# How a trained bundle navigates in a world that changed after it learned (BENCHMARKS.md,
# "Robustness"): `o4a navigate eval` of O4A on the test seeds, once per condition —
#   exact           the world it collected in
#   changes3/6      3 or 6 obstacles moved (`--changes K`: small ones removed, boxes added)
#   light           another time of day (configs/realistic.yaml's navigation_light_* keys)
#   cameras         realistic.yaml's exposure, white balance, sensor noise and blur
#   actuation0.5/1/2  the LoCoBot actuation noise at this scale, sliding along walls on
# — and OUT/robustness.json / .md with SR, SPL and CFT per bin and condition.
# A bundle trained on a noisy collection (configs/realistic.yaml) is evaluated the same way; its own
# sim keys hold during every condition, the condition's keys on top.
#
# usage: bench/robustness.sh BUILD_DIR BUNDLE MAP DATA OUT [CONDITION …]
#   SEEDS (default "1000 3000"), EPISODES per bin (default 200), CONFIG (default the bundle's own),
#   THREADS (default all cores)
# Resumable: a condition whose report is there is skipped.
set -euo pipefail
BUILD=$(cd "${1:?BUILD_DIR}" && pwd)
BUNDLE=${2:?BUNDLE} MAP=${3:?MAP} DATA=${4:?DATA} OUT=${5:?OUT}
shift 5
CONDITIONS=("$@")
[ ${#CONDITIONS[@]} -eq 0 ] && CONDITIONS=(exact changes3 changes6 light cameras actuation0.5 actuation1 actuation2)
SEEDS=${SEEDS:-1000 3000}
EPISODES=${EPISODES:-200}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
config=(); [ -n "${CONFIG:-}" ] && config=(--config "$CONFIG")
mkdir -p "$OUT"
log() { echo "[$(date +%H:%M:%S)] $*"; }

# The options of one condition, from configs/realistic.yaml's levels.
options_of() {
  local r="$ROOT/configs/realistic.yaml"
  level() { sed -n "s/^  $1: *\([^ #]*\).*/\1/p" "$r"; }
  case "$1" in
    exact) ;;
    changes*) echo "--changes ${1#changes}" ;;
    light) echo "--set sim.navigation_light_gain=$(level navigation_light_gain)" \
                "--set sim.navigation_light_turn_deg=$(level navigation_light_turn_deg)" ;;
    cameras) for k in camera_exposure_sigma camera_white_balance_sigma camera_noise_sigma camera_blur; do
               echo "--set sim.$k=$(level $k)"; done ;;
    actuation*) echo "--set sim.actuation_noise_scale=${1#actuation} --set sim.allow_sliding=true" ;;
    *) echo "unknown condition $1" >&2; exit 2 ;;
  esac
}

for condition in "${CONDITIONS[@]}"; do
  read -r -a opts <<< "$(options_of "$condition" | tr '\n' ' ')"
  for seed in $SEEDS; do
    dir="$OUT/$condition/seed$seed"
    [ -f "$dir/navigation_report.json" ] && continue
    log "$condition, seed $seed"
    mkdir -p "$OUT/$condition"
    "$BUILD/o4a" navigate eval --bundle "$BUNDLE" --map "$MAP" --data "$DATA" --episodes-per-bin "$EPISODES" \
      --seed "$seed" --methods o4a --no-trace ${THREADS:+--threads "$THREADS"} "${config[@]}" "${opts[@]}" --out "$dir" > "$dir.log" 2>&1 ||
      { echo "failed: see $dir.log" >&2; exit 1; }
  done
done

/usr/bin/python3 - "$OUT" "$SEEDS" "${CONDITIONS[@]}" <<'PY'
import json, sys
out, seeds, conditions = sys.argv[1], sys.argv[2].split(), sys.argv[3:]
bins = ["easy", "medium", "hard", "very_hard"]
table = {}
for c in conditions:
    runs = [json.load(open(f"{out}/{c}/seed{s}/navigation_report.json"))["o4a"] for s in seeds]
    table[c] = {b: {m: sum(r[b][m] for r in runs) / len(runs) for m in ("sr", "spl", "cft")}
                for b in bins + ["overall"]}
json.dump({"seeds": seeds, "conditions": table}, open(f"{out}/robustness.json", "w"), indent=1)
lines = ["| condition | SR easy / medium / hard / very hard | SR overall | SPL | CFT |", "|---|---|---|---|---|"]
for c, t in table.items():
    lines.append(f"| {c} | " + " / ".join(f"{t[b]['sr']:.3f}" for b in bins) +
                 f" | {t['overall']['sr']:.3f} | {t['overall']['spl']:.3f} | {t['overall']['cft']:.3f} |")
open(f"{out}/robustness.md", "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
PY
