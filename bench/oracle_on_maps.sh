#!/usr/bin/env bash
# The shortest-path oracle (the reference of SPL) alone on every built-in map, seeds 1000 and 3000,
# 200 episodes per bin: the same episodes as bench/navigation_recipe.sh's evaluations, which depend
# only on the map and the seed. The oracle reads no model, but `navigate eval` wants a bundle: a
# quick demo's is made once (about 3 minutes) and named for every map with --env.
# Usage: bench/oracle_on_maps.sh BUILD_DIR OUT      (about 20 s a map and seed on 2 cores)
set -euo pipefail
BUILD=$1 OUT=$2
ROOT=$(cd "$(dirname "$0")/.." && pwd)
O4A="$BUILD/o4a"
mkdir -p "$OUT"
[ -f "$OUT/quick/bundle/bundle.yaml" ] || "$O4A" demo --quick --map lab_scan --out "$OUT/quick" > "$OUT/quick.log" 2>&1
for map in apartment house gallery lab_scan office_loop; do
  for seed in 1000 3000; do
    [ -f "$OUT/${map}_$seed/navigation_report.json" ] && continue
    "$O4A" navigate eval --bundle "$OUT/quick/bundle" --env lab_scan --map "$map" --episodes-per-bin "${EPISODES:-200}" \
      --seed "$seed" --methods oracle --config "$ROOT/configs/long.yaml" --no-trace \
      --out "$OUT/${map}_$seed" > "$OUT/${map}_$seed.log" 2>&1
  done
done
/usr/bin/python3 - "$OUT" <<'PY'
import json, sys
bins = ["easy", "medium", "hard", "very_hard"]
for map in ["apartment", "house", "gallery", "lab_scan", "office_loop"]:
    for seed in (1000, 3000):
        r = json.load(open(f"{sys.argv[1]}/{map}_{seed}/navigation_report.json"))["oracle"]
        print(f"{map:12s} seed {seed} oracle SR " + " / ".join(f"{r[b]['sr']:.3f}" for b in bins) +
              f"  overall {r['overall']['sr']:.3f}  SPL {r['overall']['spl']:.4f}  CFT {r['overall']['cft']:.3f}")
PY
