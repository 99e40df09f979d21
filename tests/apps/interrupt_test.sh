#!/usr/bin/env bash
# An interrupted run leaves no half-written file: `o4a collect`, `o4a train local`, `o4a graph
# build` and `o4a navigate eval` killed with SIGTERM or SIGINT at a random point mid-run exit 143 /
# 130, leave no `.partial` behind, and a rerun (or `--resume`) gives the same bytes as an
# uninterrupted run. The kill times are drawn from O4A_INTERRUPT_SEED (printed; set it to replay).
set -euo pipefail
O4A=$1
OUT=$2
SRC=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$OUT" && mkdir -p "$OUT"
SEED=${O4A_INTERRUPT_SEED:-$RANDOM}
echo "kill times drawn with O4A_INTERRUPT_SEED=$SEED"
fail() { echo "FAIL (O4A_INTERRUPT_SEED=$SEED): $*" >&2; exit 1; }
KILLS=0
# kill_delay MAX K: seconds in [0.05, MAX], the seed's K-th draw.
kill_delay() {
  awk -v s="$SEED" -v k="$2" -v max="$1" 'BEGIN { srand(s * 1000 + k); printf "%.2f", 0.05 + (max - 0.05) * rand() }'
}

# wait_for FILE: until it exists (60 s at most).
wait_for() {
  for _ in $(seq 1 600); do
    [ -e "$1" ] && return 0
    sleep 0.1
  done
  return 1
}
no_partials() {
  local left
  [ -d "$1" ] || return 0  # killed before it made its folder
  left=$(find "$1" -name '*.partial')
  [ -z "$left" ] || fail "$2 left behind: $left"
}

# handles_signals PID: until the process catches SIGINT (bit 2 of SigCgt). A background job of a
# script starts with SIGINT ignored, so a signal sent before main() installs the handler (a slow
# start on a loaded machine) would be lost.
handles_signals() {
  local mask
  for _ in $(seq 1 600); do
    mask=$(awk '/^SigCgt:/ {print $2}' "/proc/$1/status" 2>/dev/null) || return 1
    [ -n "$mask" ] && (( 0x$mask & 0x2 )) && return 0
    sleep 0.05
  done
  return 1
}

# interrupt SIG NAME FILE MAX ARGS…: runs o4a ARGS, sends SIG once it handles signals, FILE exists
# (- : no file to wait for) and a random delay up to MAX seconds has passed (short enough for the run
# not to finish first), and checks the exit code the signal must give (143 for TERM, 130 for INT).
interrupt() {
  local sig=$1 name=$2 file=$3 delay pid rc=0 expected
  KILLS=$((KILLS + 1))
  delay=$(kill_delay "$4" $KILLS)
  shift 4
  "$O4A" "$@" > /dev/null 2>&1 &
  pid=$!
  handles_signals $pid || fail "$name never installed its signal handlers"
  [ "$file" = - ] || wait_for "$file" || fail "$name never wrote $file"
  sleep "$delay"
  kill -"$sig" $pid
  wait $pid || rc=$?
  expected=$([ "$sig" = TERM ] && echo 143 || echo 130)
  [ $rc -eq "$expected" ] || fail "$name killed by SIG$sig after ${delay} s: exit $rc, expected $expected (finished too early?)"
}

COLLECT=(collect --map apartment --trajectories 30 --steps 100 --image-size 32 --seed 7 --threads 1)
"$O4A" "${COLLECT[@]}" --out "$OUT/ref.h5" > /dev/null 2>&1
for sig in TERM INT; do
  interrupt $sig "collect" "$OUT/c_$sig/data.h5.partial" 0.3 "${COLLECT[@]}" --out "$OUT/c_$sig/data.h5"
  no_partials "$OUT/c_$sig" "collect killed by SIG$sig"
  [ ! -e "$OUT/c_$sig/data.h5" ] || fail "collect killed by SIG$sig left a dataset"
  "$O4A" "${COLLECT[@]}" --out "$OUT/c_$sig/data.h5" > /dev/null 2>&1
  cmp -s "$OUT/ref.h5" "$OUT/c_$sig/data.h5" || fail "collect rerun after SIG$sig differs from an uninterrupted run"
done

TINY=(--set sim.image_width=32 --set sim.image_height=32 --set model.embedding_dim=16 --set model.feature_dim=32
      --set model.encoder_width=8 --set model.ik_hidden=64 --set model.fk_hidden=64 --set model.geo_hidden=64
      --set model.geo_code_dim=8 --set train_local.batch_size=32 --set train_local.checkpoint_every=10
      --set train_local.log_every=5 --set train_local.validation_fraction=0.2 --set train_local.steps=200)
"$O4A" collect --map apartment --trajectories 5 --steps 60 --image-size 32 --seed 5 --out "$OUT/tiny.h5" >/dev/null 2>&1
TRAIN=(train local --data "$OUT/tiny.h5" --threads 1 "${TINY[@]}")
"$O4A" "${TRAIN[@]}" --out "$OUT/full" > /dev/null 2>&1
for sig in TERM INT; do
  B="$OUT/t_$sig"
  interrupt $sig "train local" "$B/checkpoints/local.pt" 0.5 "${TRAIN[@]}" --out "$B"
  no_partials "$B" "train local killed by SIG$sig"
  "$O4A" "${TRAIN[@]}" --out "$B" --resume > "$OUT/resume_$sig.txt" 2>/dev/null
  grep -q "resumed at" "$OUT/resume_$sig.txt" || fail "resume after SIG$sig did not start from the checkpoint"
  cmp -s "$OUT/full/logs/local.csv" "$B/logs/local.csv" || fail "resumed run after SIG$sig: the loss log differs"
  for f in backbone.pt ik.pt bundle.yaml; do
    cmp -s "$OUT/full/$f" "$B/$f" || fail "resumed run after SIG$sig: $f differs from an uninterrupted run's"
  done
  no_partials "$B" "train local resumed after SIG$sig"
done
# graph build (about 3 s here) and navigate eval (about 4 s) on a bundle of the 3,000-frame dataset.
"$O4A" train all --data "$OUT/ref.h5" --config "$SRC/configs/tiny.yaml" --threads 1 --out "$OUT/b" > /dev/null 2>&1
GRAPH=(graph build --bundle "$OUT/b" --embeddings "$OUT/b/embeddings.h5" --data "$OUT/ref.h5" --candidates exhaustive
       --threads 1)
NAV=(navigate eval --bundle "$OUT/b" --map apartment --data "$OUT/ref.h5" --episodes-per-bin 25 --threads 1 --methods o4a)
"$O4A" "${GRAPH[@]}" --out "$OUT/graph_ref.h5" > /dev/null 2>&1
"$O4A" "${NAV[@]}" --out "$OUT/nav_ref" > /dev/null 2>&1
for sig in TERM INT; do
  interrupt $sig "graph build" - 1.0 "${GRAPH[@]}" --out "$OUT/g_$sig/graph.h5"
  no_partials "$OUT/g_$sig" "graph build killed by SIG$sig"
  [ ! -e "$OUT/g_$sig/graph.h5" ] || fail "graph build killed by SIG$sig left a graph"
  "$O4A" "${GRAPH[@]}" --out "$OUT/g_$sig/graph.h5" > /dev/null 2>&1
  cmp -s "$OUT/graph_ref.h5" "$OUT/g_$sig/graph.h5" || fail "graph build rerun after SIG$sig differs"

  interrupt $sig "navigate eval" - 1.5 "${NAV[@]}" --out "$OUT/n_$sig"
  no_partials "$OUT/n_$sig" "navigate eval killed by SIG$sig"
  [ ! -e "$OUT/n_$sig/navigation_report.json" ] || fail "navigate eval killed by SIG$sig left a report"
  "$O4A" "${NAV[@]}" --out "$OUT/n_$sig" > /dev/null 2>&1
  for f in "$OUT"/nav_ref/*; do
    cmp -s "$f" "$OUT/n_$sig/$(basename "$f")" || fail "navigate eval rerun after SIG$sig: $(basename "$f") differs"
  done
done
echo "interrupt ok"
