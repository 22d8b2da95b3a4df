#!/usr/bin/env bash
# veer_node's fail-safe cases on a private roscore (fault_driver.cpp says which), with the first frame of the
# bag the closed-loop test recorded.
#   faults.sh BIN_DIR DRIVER BAG OUT_DIR
bin=$1 driver=$2 bag=$3 out=$4
source "$(dirname "$0")/roscore.sh" "$out"
rm -f "$out/ready"
[[ -f "$bag" ]] || { echo "FAIL: no bag $bag (the closed-loop test records it)"; exit 1; }
start veer_node "$bin/veer_node" _scenario:=builtin
start camera "$driver" camera "$bag"
camera_pid=$last_pid
start check "$driver" check "$bag" "$out/ready"
check_pid=$last_pid
for _ in $(seq 600); do [[ -f "$out/ready" ]] && break; kill -0 "$check_pid" 2>/dev/null || break; sleep 0.05; done
[[ -f "$out/ready" ]] && kill -KILL "$camera_pid"
status=0
wait "$check_pid" || status=$?
cat "$out/check.log"
kill -0 "${ros_pids[1]}" 2>/dev/null || { echo "FAIL: veer_node is not running"; status=1; }
exit "$status"
