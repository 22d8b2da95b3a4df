#!/usr/bin/env python3
"""Markdown table of a `veer simulate --suite ... --report FILE` report, one row per scenario.

    python3 scripts/suite_table.py docs/suite/avoid.json
"""
import json
import sys


def fmt(v, digits=3):
    return "-" if v is None else f"{v:.{digits}f}"


def main():
    data = json.load(open(sys.argv[1]))
    print("| scenario | collided | min clearance (m) | min static-scene clearance (m) | approaching below safe (s) | goal at (s) | time ratio | replans | stops | slowdowns | max joint acc (rad/s²) / jerk (rad/s³) | cycle median / p99 (ms, wall) | cycle CPU median / p99 (ms) | outcome |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in data["scenarios"]:
        feasible = r["expect"]["feasible"]
        if r["collided"]:
            outcome = "collision"
        elif feasible:
            outcome = "goal reached" if r["reached_goal"] else "goal NOT reached"
        else:
            outcome = "stopped and waited" if not r["reached_goal"] else "reached a blocked goal"
        static = r.get("min_static_clearance")
        if static is not None and static < 0.0:
            outcome += ", touches the static scene"
        cycle = r.get("cycle_ms") or {}
        cpu = r.get("cycle_cpu_ms") or {}
        print(f"| {r['scenario']} | {'YES' if r['collided'] else 'no'} | {fmt(r['min_clearance'])} | {fmt(static, 4)} | "
              f"{fmt(r.get('time_approaching_below_safe_s'), 2)} | "
              f"{fmt(r['time_to_goal'], 2) if r['reached_goal'] else '-'} | {fmt(r.get('time_ratio'), 2)} | "
              f"{r['replans']} | {r['stops']} | {r['slowdowns']} | "
              f"{fmt(r.get('max_joint_acceleration_rad_s2'), 1)} / {fmt(r.get('max_joint_jerk_rad_s3'), 0)} | "
              f"{fmt(cycle.get('median'), 1)} / {fmt(cycle.get('p99'), 1)} | "
              f"{fmt(cpu.get('median'), 1)} / {fmt(cpu.get('p99'), 1)} | {outcome} |")


if __name__ == "__main__":
    main()
