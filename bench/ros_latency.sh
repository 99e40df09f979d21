#!/usr/bin/env bash
# What the ROS loop adds to a decision: the navigator node's time from the sensor callback
# (the synchronised front/back/scan triple) to the cmd_vel publish, against the library's own
# step (Navigator::Act) inside it, over the decisions of a goal driven through
# ros/launch/loop.launch. The bundle is the quick demo's (the demo's networks and 64 x 64 views).
#
# usage: bench/ros_latency.sh BUILD_DIR [OUT_DIR] [DECISIONS]   (default 300 decisions)
set -euo pipefail
BUILD=${1:-build}
OUT=${2:-$BUILD/bench_out/ros_latency}
DECISIONS=${3:-300}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=$(cd "$BUILD" && pwd)
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)

if [ ! -f "$OUT/demo/bundle/bundle.yaml" ]; then
  echo "== a bundle: o4a demo --quick"
  "$BUILD/o4a" demo --quick --out "$OUT/demo" > "$OUT/demo.log" 2>&1
fi

MASTER_PID="" LAUNCH_PID=""
cleanup() {
  [ -n "$LAUNCH_PID" ] && kill -INT "$LAUNCH_PID" 2>/dev/null && timeout 10 tail --pid="$LAUNCH_PID" -f /dev/null || true
  [ -n "$MASTER_PID" ] && kill "$MASTER_PID" 2>/dev/null || true
}
trap cleanup EXIT
source "$ROOT/ros/private_master.sh"
start_private_master "$OUT" || { echo "rosmaster did not come up" >&2; exit 1; }
export ROS_PACKAGE_PATH=$BUILD/ros

# One goal gives all the decisions: the dataset's last frame, with STOP turned off (the
# navigator's ~set over the bundle's config) so that it drives until --max-steps.
rosparam set /o4a_navigator_node/set "['nav.stop_threshold=0', 'nav.stop_on_reversed_goal=false', 'nav.blocked_after=100000']"
GOAL=$(/usr/bin/python3 -c 'import h5py, sys; f = h5py.File(sys.argv[1]); print(len(f["envs/apartment/front"]) - 1)' \
  "$OUT/demo/data.h5")
rm -f "$OUT/latency.csv"
roslaunch "$ROOT/ros/launch/loop.launch" bundle:="$OUT/demo/bundle" dataset:="$OUT/demo/data.h5" \
  start_x:=1.0 start_y:=1.0 start_theta:=0.0 linear_speed:=2.0 angular_speed:=4.0 settle_time:=0.05 \
  latency_log:="$OUT/latency.csv" > "$OUT/launch.log" 2>&1 &
LAUNCH_PID=$!
echo "== $DECISIONS decisions through ROS"
"$BUILD/ros/o4a_send_goal" --frame "$GOAL" --max-steps "$DECISIONS" --timeout 600 > "$OUT/goal.log" || true
tail -1 "$OUT/goal.log" | head -c 200 && echo

/usr/bin/python3 - "$OUT/latency.csv" <<'PY'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert rows, "no decisions logged"
def q(values, p):
    v = sorted(values)
    return v[min(len(v) - 1, int(p * (len(v) - 1) + 0.5))]
col = {k: [float(r[k]) for r in rows] for k in ("total_ms", "act_ms", "overhead_ms")}
print(f"decisions {len(rows)}")
for k, label in (("total_ms", "sensor callback -> cmd_vel"), ("act_ms", "Navigator::Act (the library's step)"),
                 ("overhead_ms", "added by the ROS loop")):
    print(f"{label:38s} median {statistics.median(col[k]):.3f} ms   p99 {q(col[k], 0.99):.3f} ms")
print(f"ratio total / Act (medians) {statistics.median(col['total_ms']) / statistics.median(col['act_ms']):.3f}")
PY
