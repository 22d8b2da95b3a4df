#!/usr/bin/env bash
# The default demo closed over ROS: veer_sim_node (the simulated cell: camera, tf, joint states, arm) and
# veer_node (the controller) on a private roscore. Judged by the simulator's ground truth: no collision, goal
# reached. Also: image stamp -> command publish latency against the node's in-process cycle time, and
# `veer replay-bag` on the bag of the run gives the same decisions, and its HTML replay has one frame per decision on
# a frame, with that decision.
#   closed_loop.sh BIN_DIR VEER OUT_DIR
# The camera renders at 128x106 (Kinect V2's field of view) to keep the test short.
bin=$1 veer=$2 out=$3
source "$(dirname "$0")/roscore.sh" "$out"
rm -f "$out/report.json" "$out/node_stats.json" "$out/loop.bag"

config="$(dirname "$0")/reproducible_controller.yaml"
start veer_node "$bin/veer_node" _scenario:=builtin _controller_config:="$config" _stats_file:="$out/node_stats.json"
node_pid=$last_pid
sim_status=0
timeout 60 "$bin/veer_sim_node" _width:=128 _height:=106 _report:="$out/report.json" _bag:="$out/loop.bag" \
  >"$out/veer_sim_node.log" 2>&1 || sim_status=$?
kill -INT "$node_pid"
for _ in $(seq 50); do kill -0 "$node_pid" 2>/dev/null || break; sleep 0.1; done
tail -3 "$out/veer_sim_node.log"
[[ -f "$out/report.json" ]] || { echo "FAIL: no report (veer_sim_node exit $sim_status)"; cat "$out/veer_node.log"; exit 1; }

python3 - "$out/report.json" "$out/node_stats.json" <<'PY'
import json, sys
report = json.load(open(sys.argv[1]))
stats = json.load(open(sys.argv[2]))
lat, cyc = stats["latency_ms"], stats["cycle_ms"]
print(f"ground truth: collided {report['collided']}, min clearance {report['min_clearance']:.3f} m, "
      f"goal reached {report['reached_goal']} at {report['time_to_goal']} s, replans {report['replans']}, "
      f"stops {report['stops']}, rejected decisions {report['rejected_decisions']}")
print(f"veer_node: {stats['steps']} steps, {stats['frames_used']} frames, image stamp -> command publish "
      f"median {lat['median']:.2f} ms, p95 {lat['p95']:.2f} ms; in-process cycle median {cyc['median']:.2f} ms, "
      f"p95 {cyc['p95']:.2f} ms")
failures = []
if report["collided"]: failures.append("collision (ground truth)")
if not report["reached_goal"]: failures.append("goal not reached")
if report["rejected_decisions"]: failures.append(f"{report['rejected_decisions']} decisions rejected by the arm")
if stats["frames_used"] < 0.9 * report["frames"]: failures.append("the node used fewer than 90 % of the frames")
if lat["median"] > cyc["median"] + 2.0: failures.append("median latency more than 2 ms above the cycle time")
if stats["errors"]: failures.append(f"{stats['errors']} input errors logged")
for f in failures: print("FAIL:", f)
sys.exit(1 if failures else 0)
PY
[[ $sim_status -eq 0 ]] || { echo "FAIL: veer_sim_node exit $sim_status"; exit 1; }
if [[ -n "$veer" ]]; then
  rm -f "$out/replay.html"
  "$veer" replay-bag "$out/loop.bag" --controller-config "$config" --report "$out/replay.json" --html "$out/replay.html" ||
    { echo "FAIL: the replay of the bag differs"; exit 1; }
  python3 - "$out/replay.json" "$out/replay.html" <<'PY'
import json, re, sys
live = json.load(open(sys.argv[1]))["live_frame_decisions"]
page = open(sys.argv[2]).read()
found = re.search(r'<script type="application/json" id="veer-replay">(.*?)</script>', page, re.S)
if not found: sys.exit("FAIL: no veer-replay JSON in the HTML replay")
replay = json.loads(found.group(1))
frames = replay["frames"]
decisions = [f["decision"] for f in frames]
times = [f["t"] for f in frames]
print(f"HTML replay: {len(frames)} frames, {sum(1 for f in frames if f['hulls'])} with hulls; "
      f"{len(live)} live decisions on frames")
failures = []
if replay["format"] != "veer-replay": failures.append("not a veer-replay")
if decisions != live: failures.append("the frames' decisions are not the live decisions on frames")
if times != sorted(times): failures.append("frame times go backwards")
if not all(f["links"] for f in frames): failures.append("a frame without the arm")
for f in failures: print("FAIL:", f)
sys.exit(1 if failures else 0)
PY
fi
