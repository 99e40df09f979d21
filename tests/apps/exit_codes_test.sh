#!/usr/bin/env bash
# Every kind of failure exits with the code docs/FORMATS.md documents and prints exactly one
# line, "o4a: error: ...", naming the file (or option) and the field at fault.
set -euo pipefail
O4A=$1
OUT=$2
rm -rf "$OUT" && mkdir -p "$OUT"
fail() { echo "FAIL: $*" >&2; exit 1; }
SRC=$(cd "$(dirname "$0")/../.." && pwd)

# expect CODE PATTERN -- COMMAND...: the exit code, one stderr line, and the line names PATTERN.
expect() {
  local code=$1 pattern=$2
  shift 3
  local rc=0
  "$@" > "$OUT/stdout.txt" 2> "$OUT/stderr.txt" || rc=$?
  [ "$rc" -eq "$code" ] || fail "$*: expected exit $code, got $rc: $(cat "$OUT/stderr.txt")"
  [ "$(wc -l < "$OUT/stderr.txt")" -eq 1 ] || fail "$*: expected one line on stderr, got: $(cat "$OUT/stderr.txt")"
  grep -q "^o4a: error: " "$OUT/stderr.txt" || fail "$*: the line does not start with 'o4a: error: '"
  grep -qF -- "$pattern" "$OUT/stderr.txt" || fail "$*: '$pattern' not named in: $(cat "$OUT/stderr.txt")"
}

# --help is not an error.
"$O4A" --help > /dev/null || fail "--help did not exit 0"
"$O4A" collect --help > /dev/null || fail "collect --help did not exit 0"

# 2, bad input: CLI11's own rejections share the code of o4a's.
expect 2 "--bogus" -- "$O4A" collect --map apartment --bogus --out "$OUT/d.h5"
expect 2 "--out is required" -- "$O4A" collect --map apartment
expect 2 "A subcommand is required" -- "$O4A"
expect 2 "--trajectories" -- "$O4A" collect --map apartment --trajectories abc --out "$OUT/d.h5"
# Counts <= 0 are errors, not "the config's default".
for opt in "--trajectories 0" "--steps 0" "--image-size -3" "--threads 0"; do
  # shellcheck disable=SC2086
  expect 2 "${opt%% *}" -- "$O4A" collect --map apartment $opt --out "$OUT/d.h5"
done
[ ! -e "$OUT/d.h5" ] || fail "a rejected collect wrote its output"
expect 2 "--image-size" -- "$O4A" render --map apartment --pose 1,1,0 --image-size 0 --out "$OUT/v.png"
expect 2 "--k" -- "$O4A" isomap --points "$OUT/p.csv" --k 0 --out "$OUT/y.csv"
expect 2 "--episodes-per-bin" -- "$O4A" navigate eval --bundle "$OUT/b" --map apartment --episodes-per-bin 0 --out "$OUT/n"
for opt in "--wormhole nan" "--closure-distance -1" "--closure-angle inf"; do
  # shellcheck disable=SC2086
  expect 2 "${opt%% *}" -- "$O4A" audit graph --graph "$OUT/g.h5" --data "$OUT/d.h5" --out "$OUT/audit" $opt
done

# An output image whose extension OpenCV cannot write: named, not an abort.
expect 2 "$OUT/view.xyz" -- "$O4A" render --map apartment --pose 2,2,30 --out "$OUT/view.xyz"
[ ! -e "$OUT/view.xyz" ] && [ ! -e "$OUT/view.xyz.partial" ] || fail "a rejected image left a file"

# A misspelled key in a --config file is rejected like one in --set, naming the file and the key.
printf 'sim:\n  image_widht: 32\n' > "$OUT/typo.yaml"
expect 2 "typo.yaml [sim.image_widht]" -- "$O4A" collect --map apartment --config "$OUT/typo.yaml" --out "$OUT/d.h5"
printf 'base: %s\nnav:\n  stop_treshold: 3\n' "$SRC/configs/demo.yaml" > "$OUT/typo_base.yaml"
expect 2 "[nav.stop_treshold]" -- "$O4A" collect --map apartment --config "$OUT/typo_base.yaml" --out "$OUT/d.h5"
# ... while a config that holds a subset of demo.yaml's keys runs.
"$O4A" render --map apartment --pose 2,2,30 --config "$SRC/configs/tiny.yaml" --out "$OUT/tiny.png" \
  > /dev/null || fail "configs/tiny.yaml was rejected"

# Map numbers out of range or not finite: the YAML file and the field.
cp "$SRC/maps/apartment.pgm" "$OUT/plan.pgm"
for res in 1e300 .nan -0.05 0; do
  printf 'image: plan.pgm\nresolution: %s\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n' \
    "$res" > "$OUT/plan.yaml"
  expect 2 "plan.yaml [resolution]" -- "$O4A" maps show "$OUT/plan.yaml" --out "$OUT/plan.png"
done
printf 'image: plan.pgm\nresolution: 0.05\norigin: [.inf, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n' \
  > "$OUT/plan.yaml"
expect 2 "plan.yaml [origin]" -- "$O4A" maps show "$OUT/plan.yaml" --out "$OUT/plan.png"

# A dataset whose header declares more data than the machine holds is refused before allocation.
/usr/bin/python3 - "$OUT/huge.h5" <<'PY'
import sys, h5py
with h5py.File(sys.argv[1], "w") as f:
    f.create_dataset("pts", shape=(2**50, 2), dtype="f8", chunks=(1024, 2))  # no data stored
PY
expect 2 "huge.h5 [/pts]" -- "$O4A" isomap --points "$OUT/huge.h5:/pts" --out "$OUT/y.csv"

# 3, numerical failure: the input parsed, the numbers did not work out. Training at an absurd
# learning rate diverges; coincident points have no Isomap (that one is bad input: 2).
"$O4A" collect --map apartment --trajectories 3 --steps 40 --image-size 32 --seed 3 --threads 1 --out "$OUT/small.h5" \
  > /dev/null 2>&1 || fail "collect for the numerical cases"
printf 'base: %s\ntrain_local:\n  learning_rate: 1.0e+12\n  steps: 30\n  batch_size: 16\n' "$SRC/configs/demo.yaml" \
  > "$OUT/wild_lr.yaml"
expect 3 "training diverged" -- "$O4A" train local --data "$OUT/small.h5" --config "$OUT/wild_lr.yaml" \
  --set sim.image_width=32 --set sim.image_height=32 --threads 1 --out "$OUT/diverged"
for _ in $(seq 20); do echo "1.5,2.5"; done > "$OUT/same.csv"
expect 2 "same.csv: isomap: all 20 points coincide" -- "$O4A" isomap --points "$OUT/same.csv" --k 5 --out "$OUT/y.csv"

# 4, I/O error: the input was fine, the output cannot be written.
: > "$OUT/a_file"
expect 4 "$OUT/a_file/view.png" -- "$O4A" render --map apartment --pose 2,2,30 --out "$OUT/a_file/view.png"

echo "exit codes ok"
