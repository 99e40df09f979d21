#!/usr/bin/env bash
# Navigation through ROS against the C++ API: the same sampled episodes on one bundle, run by
# o4a_ros_episodes in-process and then through rosmaster, o4a_sim_node and o4a_navigator_node
# (ros/launch/loop.launch), with SR and the number of identical action sequences.
#
# usage: bench/ros_parity.sh BUILD_DIR BUNDLE MAP [EPISODES_PER_BIN] [SEED] [OUT_DIR]
#   (defaults: 13 a bin, i.e. 52 episodes; seed 1000)
set -euo pipefail
BUILD=$(cd "${1:?BUILD_DIR}" && pwd)
BUNDLE=$(cd "${2:?BUNDLE}" && pwd)
MAP=${3:?MAP}
PER_BIN=${4:-13}
SEED=${5:-1000}
OUT=${6:-$BUILD/bench_out/ros_parity}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)

MASTER_PID="" LAUNCH_PID=""
cleanup() {
  [ -n "$LAUNCH_PID" ] && kill -INT "$LAUNCH_PID" 2>/dev/null && timeout 10 tail --pid="$LAUNCH_PID" -f /dev/null || true
  [ -n "$MASTER_PID" ] && kill "$MASTER_PID" 2>/dev/null || true
}
trap cleanup EXIT
source "$ROOT/ros/private_master.sh"
start_private_master "$OUT" || { echo "rosmaster did not come up" >&2; exit 1; }
export ROS_PACKAGE_PATH=$BUILD/ros

# Fast twists (the sim node integrates them into the same discrete steps at any speed).
roslaunch "$ROOT/ros/launch/loop.launch" map:="$MAP" bundle:="$BUNDLE" linear_speed:=2.0 angular_speed:=4.0 \
  settle_time:=0.05 > "$OUT/launch.log" 2>&1 &
LAUNCH_PID=$!
"$BUILD/ros/o4a_ros_episodes" --bundle "$BUNDLE" --map "$MAP" --episodes-per-bin "$PER_BIN" --seed "$SEED" |
  tee "$OUT/episodes.txt"
