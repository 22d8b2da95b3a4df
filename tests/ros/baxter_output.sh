#!/usr/bin/env bash
# veer_node with ~output baxter commands the Baxter SDK's /robot/limb/left/joint_command (fault_driver.cpp says
# what is checked), fed with the first frame of the closed-loop test's bag.
#   baxter_output.sh BIN_DIR DRIVER BAG OUT_DIR
bin=$1 driver=$2 bag=$3 out=$4
source "$(dirname "$0")/roscore.sh" "$out"
[[ -f "$bag" ]] || { echo "FAIL: no bag $bag (the closed-loop test records it)"; exit 1; }
start veer_node "$bin/veer_node" _scenario:=builtin _output:=baxter
start camera "$driver" camera "$bag"
"$driver" baxter "$bag"
