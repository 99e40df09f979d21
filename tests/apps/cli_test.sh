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
