#!/usr/bin/env bash
# demo.launch starts RViz with launch/demo.rviz exactly when there is a display, and that configuration shows
# veer_node's markers (RViz itself is not run: no display here).
#   launch.sh ROS_PACKAGE_DIR
set -euo pipefail
pkg=$1
export ROS_PACKAGE_PATH="$pkg:${ROS_PACKAGE_PATH:-/usr/share}" ROS_HOME="${TMPDIR:-/tmp}/veer_launch_test"
nodes() { roslaunch --nodes "$pkg/launch/demo.launch" | sort | tr '\n' ' '; }
without=$(env -u DISPLAY bash -c "$(declare -f nodes); pkg=$pkg; nodes")
with=$(DISPLAY=:99 bash -c "$(declare -f nodes); pkg=$pkg; nodes")
echo "without a display: $without"
echo "with a display: $with"
[[ $without == "/veer_node /veer_sim_node " ]] || { echo "FAIL: nodes without a display"; exit 1; }
[[ $with == "/rviz /veer_node /veer_sim_node " ]] || { echo "FAIL: nodes with a display"; exit 1; }
python3 - "$pkg/launch/demo.rviz" <<'PY'
import sys, yaml
config = yaml.safe_load(open(sys.argv[1]))
displays = {d["Class"]: d for d in config["Visualization Manager"]["Displays"]}
topic = displays.get("rviz/MarkerArray", {}).get("Marker Topic")
print("RViz markers topic:", topic)
sys.exit(0 if topic == "/veer_node/markers" and config["Visualization Manager"]["Global Options"]["Fixed Frame"] == "base" else 1)
PY
