#!/usr/bin/env bash
# Recording and importing a bag end to end: rosmaster on a free localhost port, the sim node
# driven by o4a_wander_node and recording (ros/launch/record.launch), then `o4a import
# rosbag`. Checks: the imported actions are the ones the driver sent, from odometry and from
# cmd_vel alike; each imported view is what the simulator renders at the frame's audit pose
# (the right frame was kept for each state); a tiny model trains on the import; a missing or
# mistyped topic, a truncated bag and a non-bag file exit 2 naming the bag.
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

MASTER_PID=""
cleanup() {
  [ -n "$MASTER_PID" ] && kill "$MASTER_PID" 2>/dev/null && timeout 10 tail --pid="$MASTER_PID" -f /dev/null || true
  [ -n "$MASTER_PID" ] && kill -KILL "$MASTER_PID" 2>/dev/null || true
}
trap cleanup EXIT

source "$SRC/ros/private_master.sh"
start_private_master "$OUT" || fail "rosmaster did not come up"
export ROS_PACKAGE_PATH=$ROS_BIN

# 1. Record 40 actions (the launch ends when the driver is done; the sim node closes the bag).
timeout 120 roslaunch "$SRC/ros/launch/record.launch" record:="$OUT/walk.bag" actions:=40 seed:=3 \
  linear_speed:=1.0 angular_speed:=2.0 > "$OUT/launch.log" 2>&1 || fail "recording"
[ -f "$OUT/walk.bag" ] || fail "no bag recorded"
[ ! -e "$OUT/walk.bag.active" ] || fail "the bag was left as walk.bag.active"
SENT=$(grep '^action ' "$OUT/launch.log" | awk '{print $3}' | tr '\n' ' ' | sed 's/ $//')
[ "$(echo "$SENT" | wc -w)" -eq 40 ] || fail "the driver sent $(echo "$SENT" | wc -w) actions, not 40"

# 2. Import, the motion from odometry and from cmd_vel.
TOPICS=(--front /front/image_raw --back /back/image_raw)
"$O4A" import rosbag "$OUT/walk.bag" "${TOPICS[@]}" --odom /odom --out "$OUT/odom.h5" > "$OUT/import_odom.log" 2>&1 ||
  fail "import with --odom: $(cat "$OUT/import_odom.log")"
"$O4A" import rosbag "$OUT/walk.bag" "${TOPICS[@]}" --cmd-vel /cmd_vel --out "$OUT/cmd.h5" > "$OUT/import_cmd.log" 2>&1 ||
  fail "import with --cmd-vel: $(cat "$OUT/import_cmd.log")"
grep '^imported' "$OUT/import_odom.log" "$OUT/import_cmd.log"

# 3. Actions as sent; views as rendered at the audit poses (o4a render, PPM for numpy).
/usr/bin/python3 - "$O4A" "$OUT" "$SENT" <<'PY' || fail "imported data"
import math, subprocess, sys
import h5py, numpy as np
o4a, out, sent = sys.argv[1], sys.argv[2], sys.argv[3].split()
names = {1: "FORWARD", 2: "ROTATE_LEFT", 3: "ROTATE_RIGHT"}
for f in ("odom.h5", "cmd.h5"):
    g = h5py.File(f"{out}/{f}")["envs/rosbag"]
    actions = [names[int(a)] for a in g["action"][:-1]]
    assert list(g["traj_length"][:]) == [41], (f, list(g["traj_length"][:]))
    assert actions == sent, (f, actions, sent)
    assert g["action"][-1] == -1
g = h5py.File(f"{out}/odom.h5")["envs/rosbag"]
poses = g["gt/pose"][:]
def ppm(path):
    magic, w, h, _, data = open(path, "rb").read().split(maxsplit=4)
    return np.frombuffer(data, dtype=np.uint8).reshape(int(h), int(w), 3)
for k in (0, 7, 23, 40):
    x, y, theta = poses[k]
    subprocess.run([o4a, "render", "--map", "apartment", "--pose", f"{x},{y},{math.degrees(theta)}",
                    "--out", f"{out}/render.ppm"], check=True, capture_output=True)
    view = ppm(f"{out}/render.ppm").astype(int)
    front, back = g["front"][k], g["back"][k]
    w = front.shape[1]
    assert np.array_equal(view[:, :w], front) and np.array_equal(view[:, -w:], back), f"frame {k} at {poses[k]}"
print("actions as sent (odometry and cmd_vel); views as rendered at frames 0, 7, 23, 40")
PY

# 4. Resampled to a config's size (configs/tiny.yaml: 32 x 32), the import trains.
"$O4A" import rosbag "$OUT/walk.bag" "${TOPICS[@]}" --odom /odom --config "$SRC/configs/tiny.yaml" \
  --out "$OUT/tiny.h5" > "$OUT/import_tiny.log" 2>&1 || fail "import at 32 x 32: $(cat "$OUT/import_tiny.log")"
"$O4A" train all --data "$OUT/tiny.h5" --config "$SRC/configs/tiny.yaml" --threads 1 --out "$OUT/bundle" \
  > "$OUT/train.log" 2>&1 || fail "train all on the import: $(tail -5 "$OUT/train.log")"

# 5. Bad input: exit 2, one line naming the bag (and the topic).
expect_error() {
  local what=$1 pattern=$2
  shift 2
  set +e
  "$O4A" import rosbag "$@" --out "$OUT/bad.h5" > "$OUT/bad.log" 2>&1
  local rc=$?
  set -e
  [ $rc -eq 2 ] || fail "$what: exit $rc, expected 2: $(cat "$OUT/bad.log")"
  grep -q "$pattern" "$OUT/bad.log" || fail "$what: '$(cat "$OUT/bad.log")' does not name $pattern"
  [ ! -e "$OUT/bad.h5" ] || fail "$what left $OUT/bad.h5"
}
expect_error "missing topic" "walk.bag \[/camera/back\]: no such topic" \
  "$OUT/walk.bag" --front /front/image_raw --back /camera/back --odom /odom
expect_error "mistyped topic" "walk.bag \[/scan\]: has type sensor_msgs/LaserScan" \
  "$OUT/walk.bag" --front /scan --back /back/image_raw --odom /odom
head -c 100000 "$OUT/walk.bag" > "$OUT/cut.bag"
expect_error "truncated bag" "cut.bag: cannot read the bag" "$OUT/cut.bag" "${TOPICS[@]}" --odom /odom
echo "not a bag" > "$OUT/junk.bag"
expect_error "not a bag" "junk.bag: cannot read the bag" "$OUT/junk.bag" "${TOPICS[@]}" --odom /odom
expect_error "no motion" "\[--cmd-vel/--odom\]" "$OUT/walk.bag" "${TOPICS[@]}"
echo "rosbag import: OK"
