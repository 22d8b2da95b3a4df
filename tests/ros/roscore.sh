# Sourced by the ROS tests: starts a private roscore on 127.0.0.1 on a free port and stops it, and every process
# started with `start`, when the test exits (pass, fail or signal). ROS_* variables are set for this test's
# processes only.
set -euo pipefail

ros_out=$1
mkdir -p "$ros_out"
ros_port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI="http://127.0.0.1:$ros_port" ROS_IP=127.0.0.1 ROS_HOSTNAME=127.0.0.1
export ROS_HOME="$ros_out/ros_home" ROS_LOG_DIR="$ros_out/ros_log"
ros_pids=()

stop_all() {
  local status=$?
  for ((i = ${#ros_pids[@]} - 1; i >= 0; i--)); do kill -INT "${ros_pids[i]}" 2>/dev/null || true; done
  for pid in "${ros_pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null || true
  done
  wait 2>/dev/null || true
  exit "$status"
}
trap stop_all EXIT
trap 'exit 130' INT TERM

# start NAME COMMAND...: runs COMMAND in the background, output in $ros_out/NAME.log; its pid in $last_pid.
start() {
  local name=$1
  shift
  "$@" >"$ros_out/$name.log" 2>&1 &
  last_pid=$!
  ros_pids+=("$last_pid")
}

start roscore roscore -p "$ros_port"
for _ in $(seq 100); do
  (exec 3<>"/dev/tcp/127.0.0.1/$ros_port") 2>/dev/null && break
  sleep 0.1
done
(exec 3<>"/dev/tcp/127.0.0.1/$ros_port") 2>/dev/null || { echo "roscore did not start on port $ros_port"; exit 1; }
echo "roscore on $ROS_MASTER_URI"
