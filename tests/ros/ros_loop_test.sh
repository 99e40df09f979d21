#!/usr/bin/env bash
# The ROS loop end to end: a tiny bundle trained here, rosmaster on a free localhost port,
# the sim node and the navigator node (ros/launch/loop.launch), a goal sent through the
# navigate_to_image action. Checks, against the same episode run through the C++ API
# (o4a_ros_reference): the robot takes the very same actions, STOPs, and ends within 1 m of
# the goal by the simulator's ground truth; then a cancelled goal leaves the robot standing,
# and a frozen simulator (SIGSTOP) ends a goal as stale_sensors instead of driving on.
set -euo pipefail
O4A=$1
ROS_BIN=$2
OUT=$3
SRC=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$OUT" && mkdir -p "$OUT"
fail() {
  echo "FAIL: $*" >&2
  tail -n 30 "$OUT/launch.log" >&2 2>/dev/null || true
  exit 1
}

MASTER_PID="" LAUNCH_PID=""
cleanup() {
  [ -n "$LAUNCH_PID" ] && kill -INT "$LAUNCH_PID" 2>/dev/null && timeout 10 tail --pid="$LAUNCH_PID" -f /dev/null || true
  [ -n "$LAUNCH_PID" ] && kill -KILL "$LAUNCH_PID" 2>/dev/null || true
  # roslaunch's children, should it have died without taking them along.
  for p in ${NODE_PIDS:-}; do kill -CONT "$p" 2>/dev/null || true; kill -KILL "$p" 2>/dev/null || true; done
  [ -n "$MASTER_PID" ] && kill "$MASTER_PID" 2>/dev/null && timeout 10 tail --pid="$MASTER_PID" -f /dev/null || true
  [ -n "$MASTER_PID" ] && kill -KILL "$MASTER_PID" 2>/dev/null || true
}
trap cleanup EXIT

# 1. A tiny bundle (configs/tiny.yaml: seconds) and the reference episode through the C++ API.
"$O4A" collect --map apartment --config "$SRC/configs/tiny.yaml" --threads 1 --out "$OUT/data.h5" > "$OUT/collect.log" 2>&1 ||
  fail "collect"
"$O4A" train all --data "$OUT/data.h5" --config "$SRC/configs/tiny.yaml" --threads 1 --out "$OUT/bundle" \
  > "$OUT/train.log" 2>&1 || fail "train all"
"$ROS_BIN/o4a_ros_reference" "$OUT/bundle" apartment "$OUT/data.h5" > "$OUT/reference.txt" || fail "no reference episode"
read -r _ GOAL_FRAME < <(grep '^goal_frame' "$OUT/reference.txt")
read -r _ SX SY STH < <(grep '^start' "$OUT/reference.txt")
read -r _ GX GY _ < <(grep '^goal ' "$OUT/reference.txt")
read -r _ FAR_FRAME FAR_DH < <(grep '^far_frame' "$OUT/reference.txt")
REF_ACTIONS=$(grep '^actions' "$OUT/reference.txt" | cut -d' ' -f2-)
echo "reference: frame $GOAL_FRAME, actions $REF_ACTIONS; far goal: frame $FAR_FRAME at d_h $FAR_DH"

# 2. rosmaster on a free port, everything's logs under $OUT.
source "$SRC/ros/private_master.sh"
start_private_master "$OUT" || fail "rosmaster did not come up"
export ROS_PACKAGE_PATH=$ROS_BIN

roslaunch "$SRC/ros/launch/loop.launch" bundle:="$OUT/bundle" dataset:="$OUT/data.h5" \
  start_x:="$SX" start_y:="$SY" start_theta:="$STH" linear_speed:=1.0 angular_speed:=2.0 settle_time:=0.3 \
  > "$OUT/launch.log" 2>&1 &
LAUNCH_PID=$!
for _ in $(seq 100); do
  NODE_PIDS=$(pgrep -P "$LAUNCH_PID" | tr '\n' ' ' || true)
  [ "$(echo $NODE_PIDS | wc -w)" -ge 2 ] && break
  sleep 0.1
done
SIM_PID=$(pgrep -P "$LAUNCH_PID" -f o4a_sim_node || true)
[ -n "$SIM_PID" ] || fail "the sim node did not start"

# 3. The goal through the action: the reference's actions, STOP, within 1 m of the goal.
timeout 60 "$ROS_BIN/o4a_send_goal" --frame "$GOAL_FRAME" --timeout 45 > "$OUT/goal.txt" || fail "goal not reached: $(cat "$OUT/goal.txt")"
cat "$OUT/goal.txt"
ROS_ACTIONS=$(grep '^step' "$OUT/goal.txt" | awk '{print $4}' | tr '\n' ' ' | sed 's/ $//')
[ "$ROS_ACTIONS" = "$REF_ACTIONS" ] || fail "actions through ROS '$ROS_ACTIONS' differ from the C++ API's '$REF_ACTIONS'"
read -r _ PX PY _ < <(grep '^pose ' "$OUT/goal.txt")
/usr/bin/python3 - "$PX" "$PY" "$GX" "$GY" "$(grep '^final_distance' "$OUT/reference.txt" | cut -d' ' -f2)" <<'PY' || fail "final pose"
import math, sys
px, py, gx, gy, ref = map(float, sys.argv[1:])
d = math.hypot(px - gx, py - gy)
print(f"through ROS: {d:.3f} m from the goal (C++ API: {ref:.3f} m)")
assert d < 1.0, d
assert abs(d - ref) < 1e-3, (d, ref)
PY

# 4. Cancel: a goal far away in d_h, cancelled after 0.5 s; the robot stands still.
timeout 30 "$ROS_BIN/o4a_send_goal" --frame "$FAR_FRAME" --cancel-after 0.5 > "$OUT/cancel.txt" || true
grep -q '^result cancelled' "$OUT/cancel.txt" || fail "cancel: $(cat "$OUT/cancel.txt")"
[ "$(grep '^pose ' "$OUT/cancel.txt" | cut -d' ' -f2-)" = "$(grep '^pose_later' "$OUT/cancel.txt" | cut -d' ' -f2-)" ] ||
  fail "the robot moved after the cancel: $(cat "$OUT/cancel.txt")"

# 5. A frozen simulator: the goal ends as stale_sensors, with no step taken.
kill -STOP "$SIM_PID"
timeout 30 "$ROS_BIN/o4a_send_goal" --frame "$FAR_FRAME" > "$OUT/stale.txt" || true
kill -CONT "$SIM_PID"
grep -q '^result stale_sensors steps 0' "$OUT/stale.txt" || fail "stale sensors: $(cat "$OUT/stale.txt")"
grep '^result' "$OUT/goal.txt" | grep -o 'decision latency.*'
echo "ros loop: OK"
