#!/usr/bin/env bash
# veer_node's command outputs (fault_driver.cpp says what is checked), fed with the first frame of the closed-loop
# test's bag:
# - ~output baxter commands the Baxter SDK's /robot/limb/left/joint_command;
# - ~output velocity and ~output position, two nodes on the same inputs, driving an arm that integrates the
#   velocity stream: the position stream is where that takes the arm, and a stop brakes in a ramp within the
#   acceleration limit (the demo's plant sets none: sim::kDefaultMaxAcceleration, 4 rad/s^2). Their camera is a
#   point cloud of a small cube far from the arm, so that the arm follows while it comes.
#   outputs.sh BIN_DIR DRIVER BAG OUT_DIR
bin=$1 driver=$2 bag=$3 out=$4
source "$(dirname "$0")/roscore.sh" "$out"
[[ -f "$bag" ]] || { echo "FAIL: no bag $bag (the closed-loop test records it)"; exit 1; }
start veer_node "$bin/veer_node" _scenario:=builtin _output:=baxter
baxter_node=$last_pid
start camera "$driver" camera "$bag"
camera=$last_pid
"$driver" baxter "$bag"
kill -INT "$camera" "$baxter_node"
wait "$camera" "$baxter_node" 2>/dev/null || true

config="$(dirname "$0")/reproducible_controller.yaml"
start veer_velocity "$bin/veer_node" __name:=veer_velocity _output:=velocity _scenario:=builtin _controller_config:="$config" \
  command:=stream/velocity diagnostics:=stream/velocity_diagnostics
start veer_position "$bin/veer_node" __name:=veer_position _output:=position _scenario:=builtin _controller_config:="$config" \
  command:=stream/position diagnostics:=stream/position_diagnostics
"$driver" stream "$bag" 4.0
