# Sourced by the ROS tests and benchmarks: start_private_master DIR starts rosmaster on a free
# localhost port with ROS's home and logs under DIR, exports what the nodes need to find it,
# sets MASTER_PID (the caller stops it), and returns 1 if it did not come up within 10 s.
start_private_master() {
  local dir=$1 port
  port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("localhost", 0)); print(s.getsockname()[1])')
  export ROS_MASTER_URI=http://localhost:$port ROS_HOME=$dir/ros_home ROS_LOG_DIR=$dir/ros_log ROS_IP=127.0.0.1
  rosmaster --core -p "$port" > "$dir/master.log" 2>&1 &
  MASTER_PID=$!
  for _ in $(seq 50); do
    rosparam list > /dev/null 2>&1 && return 0
    sleep 0.2
  done
  return 1
}
